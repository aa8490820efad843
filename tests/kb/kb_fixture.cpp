// Fixture KB writer for kb tests.
#include "kb/kb_fixture.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <sys/wait.h>

#include <atomic>
#include <cstdio>

#include "kb/schema.h"

namespace kbtest {

namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("sceneseer-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

ToolRun runTool(const std::string& command) {
  ToolRun r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void writeFixtureKb(const std::string& path,
                    const std::vector<std::pair<std::string, std::string>>& categories,
                    const std::vector<FixtureModel>& models) {
  auto db = kb::Database::open(path, kb::Database::Mode::Create);
  ASSERT_TRUE(db.ok()) << db.error().message;
  ASSERT_TRUE((*db)->exec(kb::schemaSql()).ok());
  int depth = 0;
  for (const auto& [name, parent] : categories) {
    auto st = (*db)->prepare("INSERT INTO categories(name, parent, origin, depth) VALUES (?, ?, 'curated', ?)");
    ASSERT_TRUE(st.ok());
    st->bind(1, name);
    if (parent.empty()) st->bindNull(2); else st->bind(2, parent);
    st->bind(3, depth++);  // increasing depth keeps parents first when read back
    ASSERT_TRUE(st->run().ok());
  }
  for (const FixtureModel& m : models) {
    auto st = (*db)->prepare(
        "INSERT INTO models(id, name, category, category_how, tags, source, source_path, "
        "content_hash, width_m, depth_m, height_m, attachment, colours, materials, mesh_path, "
        "bbox_min_x, bbox_min_y, bbox_min_z, bbox_max_x, bbox_max_y, bbox_max_z, triangle_count) "
        "VALUES (?, ?, ?, 'curated', ?, 'sh3f', 'test', 'h', 1, 1, 1, 'bottom', ?, ?, 'm.glb', "
        "-0.5, -0.5, 0, 0.5, 0.5, 1, 12)");
    ASSERT_TRUE(st.ok());
    st->bind(1, m.id).bind(2, m.name).bind(3, m.category).bind(4, m.tags).bind(5, m.colours).bind(6, m.materials);
    ASSERT_TRUE(st->run().ok());
    auto fts = (*db)->prepare(
        "INSERT INTO model_search(id, name, category, lineage, tags, colours, materials) VALUES (?, ?, ?, ?, '', ?, ?)");
    ASSERT_TRUE(fts.ok());
    fts->bind(1, m.id).bind(2, m.name).bind(3, m.category).bind(4, m.category);
    fts->bind(5, m.colours.size() > 2 ? m.colours.substr(2, m.colours.size() - 4) : "");
    fts->bind(6, m.materials.size() > 2 ? m.materials.substr(2, m.materials.size() - 4) : "");
    ASSERT_TRUE(fts->run().ok());
  }
}

}  // namespace kbtest
