// three_js.cpp: three.js' CommonJS build, embedded byte for byte by the assembler's .incbin when
// the build found it (PLAYFUL_THREE_JS_FILE), so that every replay carries its 3-D library
// wherever the program is installed; empty otherwise.
#include <cstddef>
#include <string_view>

namespace playful::sim {

#ifdef PLAYFUL_THREE_JS_FILE
// the file's bytes between two symbols, in read-only data
__asm__(
    ".section .rodata\n"
    ".balign 16\n"
    "playful_three_js_begin:\n"
    ".incbin \"" PLAYFUL_THREE_JS_FILE
    "\"\n"
    "playful_three_js_end:\n"
    ".byte 0\n"
    ".previous\n");
extern "C" const char playful_three_js_begin[];
extern "C" const char playful_three_js_end[];

/// three.js' CommonJS build as the build embedded it (empty when it did not)
std::string_view embedded_three_js() {
  return {playful_three_js_begin,
          static_cast<std::size_t>(playful_three_js_end - playful_three_js_begin)};
}
#else
std::string_view embedded_three_js() { return {}; }
#endif

}  // namespace playful::sim
