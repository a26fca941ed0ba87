// SPDX-License-Identifier: Apache-2.0
#include "unicorn_api.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace gfx::cpu::unicorn {

namespace {

// What the dynamic loader said about its last failure; dlerror() is NULL
// when it recorded none (a symbol whose value is NULL, for one).
std::string loader_error() {
  const char* e = dlerror();
  return e != nullptr ? e : "no error recorded by the dynamic loader";
}

template <class F>
void resolve(void* lib, const char* name, F& f) {
  dlerror();  // clears an earlier error, so that the one read below is dlsym's
  void* p = dlsym(lib, name);
  if (p == nullptr)
    throw std::runtime_error(std::string("Unicorn: ") + library_name() + " has no " + name + " (" + loader_error() +
                             ")");
  f = reinterpret_cast<F>(p);
}

Api load() {
  void* lib = dlopen(library_name(), RTLD_NOW | RTLD_LOCAL);  // kept open: the process's engines use it to the end
  if (lib == nullptr)
    throw std::runtime_error(std::string("Unicorn: cannot load ") + library_name() + " (" + loader_error() +
                             "; Debian package libunicorn2, installed by scripts/install-deps)");
  Api a{};
  resolve(lib, "uc_open", a.open);
  resolve(lib, "uc_close", a.close);
  resolve(lib, "uc_strerror", a.strerror);
  resolve(lib, "uc_mem_map_ptr", a.mem_map_ptr);
  resolve(lib, "uc_mmio_map", a.mmio_map);
  resolve(lib, "uc_mem_read", a.mem_read);
  resolve(lib, "uc_mem_write", a.mem_write);
  resolve(lib, "uc_reg_read", a.reg_read);
  resolve(lib, "uc_reg_write", a.reg_write);
  resolve(lib, "uc_hook_add", a.hook_add);
  resolve(lib, "uc_hook_del", a.hook_del);
  resolve(lib, "uc_emu_start", a.emu_start);
  resolve(lib, "uc_emu_stop", a.emu_stop);
  resolve(lib, "uc_ctl", a.ctl);
  return a;
}

}  // namespace

const char* library_name() { return GFX_UNICORN_LIBRARY; }

const Api& api() {
  static const Api a = load();  // a failed load throws and is tried again on the next call
  return a;
}

}  // namespace gfx::cpu::unicorn
