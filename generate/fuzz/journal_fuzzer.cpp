// libFuzzer target for the edit journal reader: any bytes as SCENE.json.journal in a scratch
// file. Checks that reading never crashes or hangs, that an error has a message, that the steps
// read are 1, 2, 3, ... and that cutting the journal to its good bytes reads back the same
// entries with no torn line. Built by scripts/fuzz.sh.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "generate/journal.h"

namespace {

const std::string& scratch() {
  static const std::string path = [] {
    char pattern[] = "/tmp/journal-fuzz-XXXXXX";
    const int fd = mkstemp(pattern);
    if (fd < 0) std::abort();
    close(fd);
    return std::string(pattern);
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  auto journal = generate::readJournal(scratch());
  if (!journal) {
    if (journal.error().message.empty()) std::abort();
    return 0;
  }
  for (size_t i = 0; i < journal->entries.size(); ++i) {
    if (journal->entries[i].step != static_cast<long long>(i) + 1) std::abort();
  }
  if (journal->good_bytes > size) std::abort();
  if (!generate::cutJournal(scratch(), journal->good_bytes)) std::abort();
  auto cut = generate::readJournal(scratch());
  if (!cut || cut->torn || cut->entries.size() != journal->entries.size()) std::abort();
  return 0;
}
