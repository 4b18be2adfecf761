// Handles and errors: the registry of live objects, the per-thread error,
// and the entry points that create, retain and release handles.
#include "capi/src/handles.h"

#include <string>
#include <vector>

using namespace lantern;
using namespace lantern::capi;

namespace {

struct ThreadError {
  LTNError code = LTN_ERROR_NONE;
  std::string message;
  std::string returned;  // keeps the message alive after ltnGetError
};
thread_local ThreadError t_error;

void retain_device(DeviceImpl* d) {
  if (d) d->refs.fetch_add(1);
}

// Sets one of a device's callbacks and its user pointer, under the lock the
// callers of callbacks hold.
template <class Fn>
void set_callback(LTNDevice device, Fn DeviceImpl::*fn_member, void* DeviceImpl::*user_member, Fn fn, void* user) {
  guard(device, [&] {
    auto* d = check<DeviceImpl>(device, Kind::Device);
    std::lock_guard<std::mutex> lock(d->callback_mutex);
    d->*fn_member = fn;
    d->*user_member = user;
  });
}

}  // namespace

LTNObjectImpl::LTNObjectImpl(Kind k, DeviceImpl* d) : kind(k), device(d) { retain_device(d); }
LTNObjectImpl::~LTNObjectImpl() = default;

namespace lantern::capi {

DeviceImpl::DeviceImpl() : LTNObjectImpl(Kind::Device, nullptr) {
  device = this;
  rtc = rtcNewDevice("verbose=0");
  if (!rtc) throw Error(ErrorCode::Unknown, "Embree could not create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  warnings.sink = &DeviceImpl::log_trampoline;
  warnings.user = this;
}

DeviceImpl::~DeviceImpl() {
  if (rtc) rtcReleaseDevice(rtc);
}

void DeviceImpl::log_trampoline(void* user, const char* message) {
  auto* d = static_cast<DeviceImpl*>(user);
  std::lock_guard<std::mutex> lock(d->callback_mutex);
  if (d->log_fn) d->log_fn(d->log_user, message);
}

std::mutex g_registry_mutex;

namespace {

// A handle's bits: the low half is the slot + 1 (so no handle is NULL), the
// high half the slot's generation (never 0).
constexpr int kSlotBits = int(sizeof(uintptr_t)) * 4;
constexpr uintptr_t kSlotMask = (uintptr_t(1) << kSlotBits) - 1;

struct Slot {
  LTNObjectImpl* object = nullptr;
  uintptr_t generation = 1;
};
// The table, guarded by g_registry_mutex. Never destroyed: a host may
// release handles from its own static destructors, after ours have run.
struct SlotTable {
  std::vector<Slot> slots;
  std::vector<uint32_t> free;
};
SlotTable& table() {
  static SlotTable* t = new SlotTable;
  return *t;
}

}  // namespace

LTNObject register_object(LTNObjectImpl* o) {
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  std::vector<Slot>& slots = table().slots;
  std::vector<uint32_t>& free_slots = table().free;
  if (free_slots.empty()) {
    if (slots.size() >= kSlotMask - 1) throw Error(ErrorCode::OutOfMemory, "too many live objects");
    free_slots.push_back(uint32_t(slots.size()));
    slots.emplace_back();
  }
  o->slot = free_slots.back();
  free_slots.pop_back();
  Slot& s = slots[o->slot];
  s.object = o;
  return reinterpret_cast<LTNObject>((s.generation << kSlotBits) | (uintptr_t(o->slot) + 1));
}

LTNObjectImpl* find_live(LTNObject h) {
  const uintptr_t bits = reinterpret_cast<uintptr_t>(h);
  const uintptr_t index = (bits & kSlotMask) - 1;  // NULL wraps to past the end
  const std::vector<Slot>& slots = table().slots;
  if (index >= slots.size()) return nullptr;
  const Slot& s = slots[index];
  return s.object && s.generation == bits >> kSlotBits ? s.object : nullptr;
}

void release_object(LTNObjectImpl* o) {
  if (o->refs.fetch_sub(1) != 1) return;
  {
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    Slot& s = table().slots[o->slot];
    s.object = nullptr;
    s.generation = (s.generation + 1) & (~uintptr_t(0) >> kSlotBits);
    if (s.generation == 0) s.generation = 1;
    table().free.push_back(o->slot);
  }
  DeviceImpl* d = o->kind == Kind::Device ? nullptr : o->device;
  delete o;
  if (d) release_object(d);
}

// The process's callback, for errors that name no device (ltnSetErrorFunction).
struct ProcessErrorFunction {
  std::mutex mutex;
  LTNErrorFunction fn = nullptr;
  void* user = nullptr;
};
ProcessErrorFunction& process_error_function() {
  static ProcessErrorFunction* p = new ProcessErrorFunction();  // never destroyed: errors may come at exit
  return *p;
}

LTNError record(DeviceImpl* device, LTNError code, const std::string& message) {
  if (t_error.code == LTN_ERROR_NONE) {
    t_error.code = code;
    t_error.message = message;
  }
  if (device) {
    std::lock_guard<std::mutex> lock(device->callback_mutex);
    if (device->error_fn) device->error_fn(device->error_user, code, message.c_str());
  } else {
    ProcessErrorFunction& p = process_error_function();
    std::lock_guard<std::mutex> lock(p.mutex);
    if (p.fn) p.fn(p.user, code, message.c_str());
  }
  return code;
}

LTNObjectImpl* live(LTNObject h, const std::string& noun) {
  if (!h) throw Error(ErrorCode::InvalidArgument, "NULL " + noun);
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  LTNObjectImpl* o = find_live(h);
  if (!o) throw Error(ErrorCode::InvalidOperation, "the " + noun + " is not a live object (released already?)");
  return o;
}

DeviceImpl* device_of(LTNObject h) {
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  LTNObjectImpl* o = find_live(h);
  return o ? o->device : nullptr;
}

std::string str(const char* s, const char* what) {
  if (!s) throw Error(ErrorCode::InvalidArgument, std::string(what) + " is NULL");
  return s;
}

}  // namespace lantern::capi

extern "C" {

LTN_API int ltnGetVersion(void) { return LANTERN_VERSION; }

LTN_API LTNError ltnGetError(const char** message) {
  LTNError code = t_error.code;
  t_error.returned = t_error.message;
  if (message) *message = code == LTN_ERROR_NONE ? "" : t_error.returned.c_str();
  t_error.code = LTN_ERROR_NONE;
  t_error.message.clear();
  return code;
}

LTN_API const char* ltnGetErrorName(LTNError code) {
  switch (enum_value(code)) {
    case LTN_ERROR_NONE: return "LTN_ERROR_NONE";
    case LTN_ERROR_UNKNOWN: return "LTN_ERROR_UNKNOWN";
    case LTN_ERROR_INVALID_ARGUMENT: return "LTN_ERROR_INVALID_ARGUMENT";
    case LTN_ERROR_INVALID_OPERATION: return "LTN_ERROR_INVALID_OPERATION";
    case LTN_ERROR_OUT_OF_MEMORY: return "LTN_ERROR_OUT_OF_MEMORY";
    case LTN_ERROR_UNSUPPORTED_FEATURE: return "LTN_ERROR_UNSUPPORTED_FEATURE";
    case LTN_ERROR_IO: return "LTN_ERROR_IO";
    case LTN_ERROR_INVALID_SCENE: return "LTN_ERROR_INVALID_SCENE";
    case LTN_ERROR_CANCELLED: return "LTN_ERROR_CANCELLED";
    case LTN_ERROR_UNKNOWN_PARAMETER: return "LTN_ERROR_UNKNOWN_PARAMETER";
  }
  return "LTN_ERROR_UNKNOWN_CODE";
}

LTN_API void ltnRetain(LTNObject o) {
  guard(o, [&] {
    if (!o) return;  // like ltnRelease(NULL)
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    LTNObjectImpl* impl = find_live(o);
    if (!impl) throw Error(ErrorCode::InvalidOperation, "ltnRetain on a handle that is not a live object");
    impl->refs.fetch_add(1);
  });
}

LTN_API void ltnRelease(LTNObject o) {
  guard(nullptr, [&] {
    if (!o) return;  // like free(NULL)
    LTNObjectImpl* impl;
    {
      std::lock_guard<std::mutex> lock(g_registry_mutex);
      impl = find_live(o);
      if (!impl) throw Error(ErrorCode::InvalidOperation, "ltnRelease on a handle that is not a live object (released twice?)");
    }
    release_object(impl);
  });
}

LTN_API LTNDevice ltnNewDevice(void) {
  LTNDevice d = nullptr;
  guard(nullptr, [&] {
    auto* impl = new DeviceImpl();
    try {
      d = static_cast<LTNDevice>(register_object(impl));
    } catch (...) {
      delete impl;
      throw;
    }
  });
  return d;
}

LTN_API void ltnSetDeviceErrorFunction(LTNDevice device, LTNErrorFunction fn, void* user) {
  set_callback(device, &DeviceImpl::error_fn, &DeviceImpl::error_user, fn, user);
}

LTN_API void ltnSetErrorFunction(LTNErrorFunction fn, void* user) {
  ProcessErrorFunction& p = process_error_function();
  std::lock_guard<std::mutex> lock(p.mutex);
  p.fn = fn;
  p.user = user;
}

LTN_API void ltnSetDeviceLogFunction(LTNDevice device, LTNLogFunction fn, void* user) {
  set_callback(device, &DeviceImpl::log_fn, &DeviceImpl::log_user, fn, user);
}

}  // extern "C"
