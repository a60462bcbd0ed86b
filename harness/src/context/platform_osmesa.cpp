// OSMesa backend (Mesa's software offscreen library; removed from Mesa 25.1, see README). We
// render into our own FBOs, so the OSMesa buffer is a 1x1 placeholder that only exists because
// OSMesaMakeCurrent requires one. libOSMesa is opened when the first context is made, not linked:
// it brings LLVM, whose relocations cost every shadelab process tens of ms at start, and only
// a render worker (or `render`) ever draws.
#include <dlfcn.h>
#include <fmt/format.h>

#include <epoxy/gl.h>
// After epoxy: osmesa.h includes GL/gl.h, whose prototypes epoxy's header replaces.
#include <GL/osmesa.h>

#include <mutex>
#include <string>
#include <type_traits>

#include "context/platforms.hpp"
#include "shadelab/error.hpp"

namespace shadelab {
namespace {

// The five entry points used, from libOSMesa opened on first use.
struct OSMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetCurrentContext) get_current_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

const OSMesaApi& osmesa() {
  static OSMesaApi api;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    void* lib = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      lib = ::dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (lib) break;
      failure += std::string(::dlerror()) + "; ";
    }
    if (!lib) return;
    auto get = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(::dlsym(lib, name));
      if (!fn) failure += fmt::format("libOSMesa has no {}; ", name);
    };
    get(api.create_context_attribs, "OSMesaCreateContextAttribs");
    get(api.destroy_context, "OSMesaDestroyContext");
    get(api.make_current, "OSMesaMakeCurrent");
    get(api.get_current_context, "OSMesaGetCurrentContext");
    get(api.get_proc_address, "OSMesaGetProcAddress");
  });
  if (!failure.empty())
    throw InternalError(fmt::format("cannot load OSMesa ({}): install libosmesa6, or try --backend egl", failure));
  return api;
}

void* osmesa_lookup(const char* name) { return reinterpret_cast<void*>(osmesa().get_proc_address(name)); }

class OSMesaPlatform final : public GLPlatform {
public:
  OSMesaPlatform() {
    const int attributes[] = {OSMESA_FORMAT,         OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,     24,
                              OSMESA_PROFILE,        OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3,
                              0};
    context_ = osmesa().create_context_attribs(attributes, nullptr);
    if (!context_)
      throw InternalError("OSMesa could not create a GL 3.3 core context (is libosmesa6 installed? "
                          "or try --backend egl)");
    make_current();
  }
  ~OSMesaPlatform() override { osmesa().destroy_context(context_); }
  std::string backend() const override { return "osmesa"; }
  void make_current() override {
    bind_gl_entry_points(osmesa_lookup);
    if (osmesa().get_current_context() != context_ &&
        !osmesa().make_current(context_, placeholder_, GL_UNSIGNED_BYTE, 1, 1))
      throw InternalError("OSMesaMakeCurrent failed");
  }

private:
  OSMesaContext context_ = nullptr;
  unsigned char placeholder_[4] = {};
};

}  // namespace

std::unique_ptr<GLPlatform> make_osmesa_platform() { return std::make_unique<OSMesaPlatform>(); }

}  // namespace shadelab
