#pragma once
// The viewer's script (viewer/src bundled with three.js by esbuild at build time), embedded in the
// library; empty when the build had no viewer/node_modules.
#include <string_view>

namespace cmdp {
std::string_view viewer_script();
}  // namespace cmdp
