// Handles and errors: the registry of live objects, the per-thread error,
// and the entry points that create, retain and release handles.
#include "capi/src/handles.h"

#include <string>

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

std::unordered_set<const LTNObjectImpl*>& registry() {
  static std::unordered_set<const LTNObjectImpl*> live;
  return live;
}

void release_object(LTNObjectImpl* o) {
  if (o->refs.fetch_sub(1) != 1) return;
  {
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    registry().erase(o);
  }
  DeviceImpl* d = o->kind == Kind::Device ? nullptr : o->device;
  delete o;
  if (d) release_object(d);
}

LTNError record(DeviceImpl* device, LTNError code, const std::string& message) {
  if (t_error.code == LTN_ERROR_NONE) {
    t_error.code = code;
    t_error.message = message;
  }
  if (device) {
    std::lock_guard<std::mutex> lock(device->callback_mutex);
    if (device->error_fn) device->error_fn(device->error_user, code, message.c_str());
  }
  return code;
}

void require_live(LTNObject o, const std::string& noun) {
  if (!o) throw Error(ErrorCode::InvalidArgument, "NULL " + noun);
  if (!registry().count(o)) throw Error(ErrorCode::InvalidOperation, "the " + noun + " is not a live object (released already?)");
}

DeviceImpl* device_of(LTNObject o) {
  if (!o) return nullptr;
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  return registry().count(o) ? o->device : nullptr;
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

LTN_API void ltnRetain(LTNObject o) {
  guard(o, [&] {
    if (!o) return;  // like ltnRelease(NULL)
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    if (!registry().count(o)) throw Error(ErrorCode::InvalidOperation, "ltnRetain on a handle that is not a live object");
    o->refs.fetch_add(1);
  });
}

LTN_API void ltnRelease(LTNObject o) {
  guard(nullptr, [&] {
    if (!o) return;  // like free(NULL)
    {
      std::lock_guard<std::mutex> lock(g_registry_mutex);
      if (!registry().count(o)) throw Error(ErrorCode::InvalidOperation, "ltnRelease on a handle that is not a live object (released twice?)");
    }
    release_object(o);
  });
}

LTN_API LTNDevice ltnNewDevice(void) {
  LTNDevice d = nullptr;
  guard(nullptr, [&] {
    auto* impl = new DeviceImpl();
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    registry().insert(impl);
    d = impl;
  });
  return d;
}

LTN_API void ltnSetDeviceErrorFunction(LTNDevice device, LTNErrorFunction fn, void* user) {
  set_callback(device, &DeviceImpl::error_fn, &DeviceImpl::error_user, fn, user);
}

LTN_API void ltnSetDeviceLogFunction(LTNDevice device, LTNLogFunction fn, void* user) {
  set_callback(device, &DeviceImpl::log_fn, &DeviceImpl::log_user, fn, user);
}

}  // extern "C"
