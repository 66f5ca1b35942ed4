#pragma once
// Writes a whole file atomically: data go to a temporary sibling, are flushed, then renamed over `path`.
#include <cstddef>
#include <string>

namespace jump {
// Throws std::runtime_error naming the path and errno's text on failure.
void writeFileAtomically(const std::string& path, const void* data, size_t size);
}
