#include "api/viewer_script.hpp"

// The bundle's bytes go into the object file as they are (the assembler's .incbin): no generated
// source of half a megabyte, and the page gets exactly the file esbuild wrote.
#ifdef CMDP_VIEWER_SCRIPT
asm(".section .rodata\n"
    ".balign 16\n"
    ".global cmdp_viewer_script_begin\n"
    ".hidden cmdp_viewer_script_begin\n"
    ".global cmdp_viewer_script_end\n"
    ".hidden cmdp_viewer_script_end\n"
    "cmdp_viewer_script_begin:\n"
    ".incbin \"" CMDP_VIEWER_SCRIPT "\"\n"
    "cmdp_viewer_script_end:\n"
    ".previous\n");
extern "C" __attribute__((visibility("hidden"))) const char cmdp_viewer_script_begin[];
extern "C" __attribute__((visibility("hidden"))) const char cmdp_viewer_script_end[];
#endif

namespace cmdp {

std::string_view viewer_script() {
#ifdef CMDP_VIEWER_SCRIPT
  return {cmdp_viewer_script_begin, static_cast<std::size_t>(cmdp_viewer_script_end - cmdp_viewer_script_begin)};
#else
  return {};
#endif
}

}  // namespace cmdp
