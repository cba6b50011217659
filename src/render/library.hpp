// library.hpp: opens a shared library at its first use (dlopen) and looks up its functions. The
// GL backends load OSMesa or EGL (and with them Mesa and LLVM, about 50 MB) this way, so that a
// program that never renders never maps them and starts faster.
#pragma once

#include <initializer_list>
#include <string>

namespace playful::render::detail {

/// the handle of the first of `names` that loads (kept for the process' lifetime); throws
/// std::runtime_error naming `what` and the loader's reason when none does
void* open_library(std::initializer_list<const char*> names, const std::string& what);

/// the address of `symbol` in `library`; throws std::runtime_error naming `what` when it is missing
void* library_symbol(void* library, const char* symbol, const std::string& what);

/// sets `function` to `symbol` in `library`, cast to the pointer's own type
template <class F>
void load_function(F& function, void* library, const char* symbol, const std::string& what) {
  function = reinterpret_cast<F>(library_symbol(library, symbol, what));
}

}  // namespace playful::render::detail
