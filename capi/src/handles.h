// The C API's handles and errors: every object a host holds is an
// LTNObjectImpl in a table of live objects, and a handle names a slot of the
// table and the slot's generation, not the object's address; every entry
// point looks its handles up there, and turns every C++ exception into an
// error code (the first per thread is kept for ltnGetError) that it also
// reports to the device's error callback. Internal to liblantern.so.
#pragma once
#include <embree3/rtcore.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <new>
#include <string>

#include "lantern/lantern.h"
#include "util/error.h"

namespace lantern::capi {

enum class Kind { Device, Scene, Mesh, Material, Light, Camera, Renderer };

inline const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Device: return "device";
    case Kind::Scene: return "scene";
    case Kind::Mesh: return "mesh";
    case Kind::Material: return "material";
    case Kind::Light: return "light";
    case Kind::Camera: return "camera";
    case Kind::Renderer: return "renderer";
  }
  return "object";
}

struct DeviceImpl;

}  // namespace lantern::capi

// What every handle points to (lantern.h's opaque struct).
struct LTNObjectImpl {
  explicit LTNObjectImpl(lantern::capi::Kind k, lantern::capi::DeviceImpl* d);
  virtual ~LTNObjectImpl();
  lantern::capi::Kind kind;
  std::atomic<int> refs{1};
  lantern::capi::DeviceImpl* device;  // retained by every object but the device itself
  uint32_t slot = 0;                  // in the table of live objects (handles.cpp)
};

namespace lantern::capi {

struct DeviceImpl : LTNObjectImpl {
  DeviceImpl();
  ~DeviceImpl() override;
  static void log_trampoline(void* user, const char* message);
  RTCDevice rtc = nullptr;
  Warnings warnings;
  std::mutex callback_mutex;
  LTNErrorFunction error_fn = nullptr;
  void* error_user = nullptr;
  LTNLogFunction log_fn = nullptr;
  void* log_user = nullptr;
};

// An enum argument as the int a C host passed: C lets any int through, and
// reading an out-of-range value as the C++ enum type is undefined.
template <class E>
int enum_value(const E& e) {
  static_assert(sizeof(E) == sizeof(int), "LTN enums are int-sized");
  int v;
  std::memcpy(&v, &e, sizeof v);
  return v;
}

// The mutex every look-up in the table of live objects holds.
extern std::mutex g_registry_mutex;

// Enters a new object into the table: its handle. A slot freed by a release
// and used again gets a new generation, so a stale handle never names the
// newer object in its slot (the address of a freed object was reused).
LTNObject register_object(LTNObjectImpl* o);
// The live object a handle names, or null (NULL, never issued, released).
// Call with g_registry_mutex held.
LTNObjectImpl* find_live(LTNObject h);

// Drops one reference; the last frees the object (and its device's reference).
void release_object(LTNObjectImpl* o);

// Records an error: first per thread kept; the device callback sees all.
LTNError record(DeviceImpl* device, LTNError code, const std::string& message);
inline LTNError to_code(ErrorCode c) { return LTNError(int(c)); }

// The live object behind a handle; throws for NULL and for handles that are
// not (or no longer) live objects, `noun` naming the handle in the message.
LTNObjectImpl* live(LTNObject h, const std::string& noun);

// The live object of kind `kind` behind a handle (throws when NULL, released
// or of another kind).
template <typename T>
T* check(LTNObject h, Kind kind) {
  LTNObjectImpl* o = live(h, std::string(kind_name(kind)) + " handle");
  if (o->kind != kind)
    throw Error(ErrorCode::InvalidArgument, std::string("expected a ") + kind_name(kind) + " handle, got a " + kind_name(o->kind));
  return static_cast<T*>(o);
}

// The device of a live handle, or null.
DeviceImpl* device_of(LTNObject o);

// Runs `body`, converting any exception into an error code.
template <typename F>
LTNError guard(LTNObject context, F&& body) {
  try {
    body();
    return LTN_ERROR_NONE;
  } catch (const Error& e) {
    return record(device_of(context), to_code(e.code()), e.what());
  } catch (const std::bad_alloc&) {
    return record(device_of(context), LTN_ERROR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return record(device_of(context), LTN_ERROR_UNKNOWN, e.what());
  } catch (...) {
    return record(device_of(context), LTN_ERROR_UNKNOWN, "unknown error");
  }
}

// A C string argument; throws naming `what` when it is NULL.
std::string str(const char* s, const char* what);

// A new object of type T on device d, registered as live.
template <typename T, typename... Args>
LTNObject make_object(DeviceImpl* d, Args&&... args) {
  T* o = new T(d, std::forward<Args>(args)...);
  try {
    return register_object(o);
  } catch (...) {
    delete o;
    throw;
  }
}

}  // namespace lantern::capi
