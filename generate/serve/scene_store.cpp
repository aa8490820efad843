// SceneStore: sessions in memory, their files on disk; see scene_store.h.
#include "generate/serve/scene_store.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "generate/atomic_file.h"
#include "generate/scene_json.h"
#include "generate/serve/scene_ids.h"

namespace generate::serve {

namespace fs = std::filesystem;

namespace {

std::string metaJson(const std::string& id, const SessionMeta& meta) {
  nlohmann::json j = {{"format", "sceneseer-studio-session"},
                      {"version", 1},
                      {"id", id},
                      {"text", meta.text},
                      {"seed", meta.seed},
                      {"condition", meta.condition},
                      {"sample", meta.sample},
                      {"editor_seed", meta.editor_seed}};
  return j.dump(2) + "\n";
}

kb::Result<SessionMeta> readMeta(const std::string& path) {
  std::ifstream in(path);
  if (!in) return kb::fail(path + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != "sceneseer-studio-session")
    return kb::fail(path + ": not a studio session file");
  SessionMeta meta;
  try {
    meta.text = j.value("text", "");
    meta.seed = j.value("seed", 1LL);
    meta.condition = j.value("condition", "full");
    meta.sample = j.value("sample", 1);
    meta.editor_seed = j.value("editor_seed", 1LL);
  } catch (const nlohmann::json::exception& e) {
    return kb::fail(path + ": " + e.what());
  }
  return meta;
}

}  // namespace

kb::Result<std::unique_ptr<SceneStore>> SceneStore::open(EnginePool& pool, const std::string& dir,
                                                         SceneStoreOptions options) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec))
    return kb::fail(dir + ": cannot create the scenes folder: " + ec.message());
  return std::unique_ptr<SceneStore>(new SceneStore(pool, dir, options));
}

kb::Result<std::shared_ptr<StudioSession>> SceneStore::openSession(const std::string& id,
                                                                   SessionMeta meta) {
  Engine& engine = pool_.next();
  std::shared_ptr<StudioSession> session(new StudioSession(id, std::move(meta), engine));
  SessionOptions options;
  options.glb = false;   // served from memory, built when asked for
  options.preview = false;
  options.editor.seed = session->meta_.editor_seed;
  options.editor.samples = options_.editor_samples;
  const std::string scene_path = (fs::path(dir_) / id / "scene.json").string();
  std::lock_guard<std::mutex> lock(engine.mutex);  // a reopened journal is replayed
  auto opened = EditSession::open(scene_path, *engine.kb, *engine.parser, options);
  if (!opened) return opened.error();
  session->edit_ = std::move(opened).value();
  return session;
}

void SceneStore::remember(const std::shared_ptr<StudioSession>& session) {
  std::lock_guard<std::mutex> lock(mutex_);
  session->last_used_ = std::chrono::steady_clock::now();
  live_[session->id()] = session;
  // Drop the least recently used sessions nobody holds, beyond the limit.
  while (live_.size() > options_.max_live_sessions) {
    auto oldest = live_.end();
    for (auto it = live_.begin(); it != live_.end(); ++it) {
      if (it->second.use_count() > 1) continue;
      if (oldest == live_.end() || it->second->last_used_ < oldest->second->last_used_) oldest = it;
    }
    if (oldest == live_.end()) break;
    (void)oldest->second->edit().writeFiles();  // best effort: the journal has every command
    live_.erase(oldest);
  }
}

kb::Result<std::shared_ptr<StudioSession>> SceneStore::create(const Scene& scene,
                                                              const SessionMeta& meta) {
  std::string id = newSceneId();
  const fs::path folder = fs::path(dir_) / id;
  std::error_code ec;
  if (!fs::create_directory(folder, ec) || ec)
    return kb::fail(folder.string() + ": cannot create the scene's folder: " + ec.message());
  Scene named = scene;
  named.id = "studio-" + id.substr(0, 8);
  if (kb::Status s = writeSceneFile(named, (folder / "scene.json").string()); !s) return s.error();
  if (kb::Status s = writeFileAtomically((folder / "session.json").string(), metaJson(id, meta)); !s)
    return s.error();
  auto session = openSession(id, meta);
  if (!session) return session.error();
  remember(*session);
  return session;
}

kb::Result<std::shared_ptr<StudioSession>> SceneStore::find(const std::string& id) {
  if (!isSceneId(id)) return std::shared_ptr<StudioSession>();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = live_.find(id); it != live_.end()) {
      it->second->last_used_ = std::chrono::steady_clock::now();
      return it->second;
    }
  }
  std::lock_guard<std::mutex> load(load_mutex_);
  {
    std::lock_guard<std::mutex> lock(mutex_);  // reopened by another request meanwhile?
    if (auto it = live_.find(id); it != live_.end()) return it->second;
  }
  const fs::path folder = fs::path(dir_) / id;
  std::error_code ec;
  if (!fs::is_regular_file(folder / "scene.json", ec)) return std::shared_ptr<StudioSession>();
  auto meta = readMeta((folder / "session.json").string());
  if (!meta) return meta.error();
  auto session = openSession(id, std::move(meta).value());
  if (!session) return session.error();
  remember(*session);
  return session;
}

bool SceneStore::remove(const std::string& id) {
  if (!isSceneId(id)) return false;
  std::shared_ptr<StudioSession> held;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = live_.find(id); it != live_.end()) {
      held = it->second;
      live_.erase(it);
    }
  }
  std::unique_ptr<std::lock_guard<std::mutex>> wait;
  if (held) wait = std::make_unique<std::lock_guard<std::mutex>>(held->mutex);  // let a request finish
  std::error_code ec;
  const fs::path folder = fs::path(dir_) / id;
  if (!fs::is_directory(folder, ec)) return held != nullptr;
  fs::remove_all(folder, ec);
  return !ec;
}

void SceneStore::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, session] : live_) {
    std::lock_guard<std::mutex> held(session->mutex);
    (void)session->edit().writeFiles();
  }
}

SceneStore::~SceneStore() { flush(); }

size_t SceneStore::liveCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return live_.size();
}

}  // namespace generate::serve
