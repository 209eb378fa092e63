#pragma once
// Where leggo's shipped data (config/, scenarios/, tools/) lives: next to an
// installed binary, PREFIX/share/leggo for PREFIX/bin/leggo (`cmake
// --install`), else the source tree the binary was built from. One place,
// for the apps' defaults and the scenario loader's fallback alike.

#include <filesystem>

namespace leggo::io {

/// The folder holding config/, scenarios/ and tools/ (found once, then kept).
const std::filesystem::path& dataRoot();

}  // namespace leggo::io
