#include "library.hpp"

#include <dlfcn.h>

#include <stdexcept>

namespace playful::render::detail {

void* open_library(std::initializer_list<const char*> names, const std::string& what) {
  // the versioned name first (the runtime package has only that), then the development link
  std::string reasons;
  for (const char* name : names) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
    const char* reason = dlerror();
    reasons += std::string(reasons.empty() ? "" : "; ") + (reason ? reason : name);
  }
  throw std::runtime_error(what + ": cannot load the library (" + reasons + ")");
}

void* library_symbol(void* library, const char* symbol, const std::string& what) {
  dlerror();
  void* address = dlsym(library, symbol);
  if (!address) throw std::runtime_error(what + ": the library has no " + symbol);
  return address;
}

}  // namespace playful::render::detail
