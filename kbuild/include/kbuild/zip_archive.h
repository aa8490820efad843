// ZipArchive: a FileSource over a zip file (a Sweet Home 3D .sh3f catalog), through libzip.
//
// The central directory is read once at open() into a name -> (index, size, crc) table, so
// exists() and crc() need no lock. libzip handles are not thread-safe, so reads borrow one
// from a small pool under a mutex and open another handle when all are busy: two importer
// threads then decompress in parallel instead of queueing on one handle.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "kb/result.h"
#include "kbuild/file_source.h"

namespace kbuild {

class ZipArchive : public FileSource {
 public:
  /// Opens the zip at `path` read-only. Error naming the file when it is missing, unreadable
  /// or not a valid zip.
  static kb::Result<std::unique_ptr<ZipArchive>> open(const std::string& path);

  ~ZipArchive() override;
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;

  /// The member's bytes, decompressed and CRC-checked. `path` as in FileSource. Thread-safe.
  kb::Result<std::vector<unsigned char>> read(const std::string& path) const override;
  bool exists(const std::string& path) const override;
  std::string describe() const override { return path_; }

  /// Member names as stored in the zip (folders included, ending in '/'), in directory order.
  std::vector<std::string> entries() const;

  /// CRC-32 of the member from the zip directory; 0 when there is no such member.
  uint32_t crc(const std::string& entry) const;

 private:
  struct Member {
    uint64_t index = 0;
    uint64_t size = 0;
    uint32_t crc = 0;
  };
  struct Handle;

  explicit ZipArchive(std::string path);
  const Member* find(const std::string& path) const;

  std::string path_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, Member> members_;  ///< Keyed by normalised path.
  mutable std::mutex pool_mutex_;
  mutable std::vector<std::unique_ptr<Handle>> idle_handles_;
};

}  // namespace kbuild
