// The library index loader (decodeLibraryIndex: YAML text -> entries, each bad entry reported and skipped)
// and its writer: what the loader accepted must encode and load back with the same entries.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "jump/library_index.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  jump::LibraryIndex index;
  try {
    jump::IndexLoadReport report;
    index = jump::decodeLibraryIndex(text, &report);
  } catch (const std::exception&) {
    return 0;  // not YAML, or not an index: refused
  }
  jump::IndexLoadReport again_report;
  const jump::LibraryIndex again = jump::decodeLibraryIndex(jump::encodeLibraryIndex(index), &again_report);
  if (again.entries.size() != index.entries.size()) std::abort();  // the writer wrote what the reader refuses
  for (size_t i = 0; i < index.entries.size(); ++i)
    if (again.entries[i].id != index.entries[i].id || again.entries[i].file != index.entries[i].file) std::abort();
  return 0;
}
