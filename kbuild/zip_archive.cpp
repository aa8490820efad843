// ZipArchive over libzip: the directory table built at open(), and reads through a pool of
// libzip handles (one per concurrent reader) guarded by a mutex.
#include "kbuild/zip_archive.h"

#include <zip.h>

namespace kbuild {

struct ZipArchive::Handle {
  explicit Handle(zip_t* z) : zip(z) {}
  ~Handle() { zip_discard(zip); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  zip_t* zip;
};

namespace {

std::string zipErrorText(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string text = zip_error_strerror(&error);
  zip_error_fini(&error);
  return text;
}

zip_t* openHandle(const std::string& path, std::string* message) {
  int code = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_RDONLY, &code);
  if (zip == nullptr) *message = zipErrorText(code);
  return zip;
}

}  // namespace

kb::Result<std::unique_ptr<ZipArchive>> ZipArchive::open(const std::string& path) {
  std::string message;
  zip_t* zip = openHandle(path, &message);
  if (zip == nullptr) return kb::fail("cannot open zip archive '" + path + "': " + message);

  std::unique_ptr<ZipArchive> archive(new ZipArchive(path));
  archive->idle_handles_.push_back(std::make_unique<Handle>(zip));

  // Directory table.
  const zip_int64_t count = zip_get_num_entries(zip, 0);
  if (count < 0) return kb::fail("cannot read the directory of zip archive '" + path + "'");
  archive->names_.reserve(static_cast<size_t>(count));
  archive->members_.reserve(static_cast<size_t>(count));
  for (zip_int64_t i = 0; i < count; ++i) {
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (zip_stat_index(zip, static_cast<zip_uint64_t>(i), 0, &stat) != 0 ||
        !(stat.valid & ZIP_STAT_NAME)) {
      return kb::fail("corrupt directory entry " + std::to_string(i) + " in zip archive '" + path +
                      "'");
    }
    std::string name = stat.name;
    archive->names_.push_back(name);
    if (!name.empty() && name.back() == '/') continue;  // A folder.
    std::optional<std::string> key = normaliseSourcePath(name);
    if (!key) continue;
    Member member;
    member.index = static_cast<uint64_t>(i);
    member.size = (stat.valid & ZIP_STAT_SIZE) ? stat.size : 0;
    member.crc = (stat.valid & ZIP_STAT_CRC) ? stat.crc : 0;
    archive->members_.emplace(std::move(*key), member);  // First of duplicates wins.
  }
  return archive;
}

ZipArchive::ZipArchive(std::string path) : path_(std::move(path)) {}

ZipArchive::~ZipArchive() = default;

const ZipArchive::Member* ZipArchive::find(const std::string& path) const {
  std::optional<std::string> key = normaliseSourcePath(path);
  if (!key) return nullptr;
  auto it = members_.find(*key);
  return it == members_.end() ? nullptr : &it->second;
}

bool ZipArchive::exists(const std::string& path) const { return find(path) != nullptr; }

std::vector<std::string> ZipArchive::entries() const { return names_; }

uint32_t ZipArchive::crc(const std::string& entry) const {
  const Member* member = find(entry);
  return member == nullptr ? 0 : member->crc;
}

kb::Result<std::vector<unsigned char>> ZipArchive::read(const std::string& path) const {
  const Member* member = find(path);
  if (member == nullptr) return kb::fail("'" + path + "' not found in zip archive '" + path_ + "'");

  // Borrow a handle, or open one more when every handle is in use.
  std::unique_ptr<Handle> handle;
  {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    if (!idle_handles_.empty()) {
      handle = std::move(idle_handles_.back());
      idle_handles_.pop_back();
    }
  }
  if (handle == nullptr) {
    std::string message;
    zip_t* zip = openHandle(path_, &message);
    if (zip == nullptr) return kb::fail("cannot reopen zip archive '" + path_ + "': " + message);
    handle = std::make_unique<Handle>(zip);
  }
  auto give_back = [&] {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    idle_handles_.push_back(std::move(handle));
  };

  // Decompress; libzip checks the CRC when the last byte is read.
  std::vector<unsigned char> bytes(member->size);
  zip_file_t* file = zip_fopen_index(handle->zip, member->index, 0);
  if (file == nullptr) {
    std::string message = zip_strerror(handle->zip);
    give_back();
    return kb::fail("cannot open '" + path + "' in zip archive '" + path_ + "': " + message);
  }
  uint64_t done = 0;
  std::string message;
  while (done < member->size) {
    const zip_int64_t n = zip_fread(file, bytes.data() + done, member->size - done);
    if (n < 0) {
      message = zip_file_strerror(file);
      break;
    }
    if (n == 0) {
      message = "member is shorter than its directory entry says";
      break;
    }
    done += static_cast<uint64_t>(n);
  }
  if (message.empty()) {
    // Reading past the end makes libzip verify the CRC of the whole member.
    unsigned char extra;
    if (zip_fread(file, &extra, 1) < 0) message = zip_file_strerror(file);
  }
  zip_fclose(file);
  give_back();
  if (!message.empty()) {
    return kb::fail("cannot read '" + path + "' in zip archive '" + path_ + "': " + message);
  }
  return bytes;
}

}  // namespace kbuild
