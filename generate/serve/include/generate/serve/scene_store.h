// The studio's scenes: one editing session per scene, kept on disk with the same files and
// journal as `generate edit` (editor_session.h) so that they survive a restart of the server.
//
// Layout under the scenes folder: ID/scene.json (the current scene), ID/scene.json.base and
// ID/scene.json.journal (the session's journal), ID/session.json (what the scene was made from
// and the session's seed). IDs are scene_ids.h's, so a folder name is never taken from a client
// unchecked. Sessions live in memory while used; the least recently used are dropped beyond a
// limit (their scene.json rewritten) and reopened (journal replayed) on the next request. Each session has its own mutex,
// so sessions never see each other's state, and is bound to one engine of the pool.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "generate/editor_session.h"
#include "generate/scene.h"
#include "generate/serve/engines.h"
#include "kb/result.h"

namespace generate::serve {

/// What a studio scene was made from (ID/session.json).
struct SessionMeta {
  std::string text;
  long long seed = 1;         ///< Generation seed.
  std::string condition = "full";
  int sample = 1;             ///< 1-based index among the samples of one request.
  long long editor_seed = 1;  ///< EditorOptions::seed of the session (replay needs the same).
};

class StudioSession {
 public:
  const std::string& id() const { return id_; }
  const SessionMeta& meta() const { return meta_; }
  Engine& engine() { return engine_; }

  /// Held by a request for as long as it reads or changes the session.
  std::mutex mutex;
  /// The editing session. Use with `mutex` held, and `engine().mutex` too for anything that
  /// reads the KB (apply, GLB, preview).
  EditSession& edit() { return *edit_; }
  /// Applied steps since the session was opened in this process, undo and redo included; a
  /// client compares it to know whether its copy is current.
  long long version = 0;
  /// Outputs cached for one version (GLB; preview at one size).
  std::string glb;
  long long glb_version = -1;
  std::string png;
  long long png_version = -1;
  int png_width = 0, png_height = 0;

 private:
  friend class SceneStore;
  StudioSession(std::string id, SessionMeta meta, Engine& engine)
      : id_(std::move(id)), meta_(std::move(meta)), engine_(engine) {}
  std::string id_;
  SessionMeta meta_;
  Engine& engine_;
  std::unique_ptr<EditSession> edit_;
  std::chrono::steady_clock::time_point last_used_;
};

struct SceneStoreOptions {
  size_t max_live_sessions = 256;  ///< Sessions kept in memory at once.
  int editor_samples = 240;        ///< EditorOptions::samples.
};

class SceneStore {
 public:
  /// `dir` is created when missing. The pool must outlive the store.
  static kb::Result<std::unique_ptr<SceneStore>> open(EnginePool& pool, const std::string& dir,
                                                      SceneStoreOptions options = {});

  /// Stores a new scene under a fresh id and opens its session. Errors: files not written.
  kb::Result<std::shared_ptr<StudioSession>> create(const Scene& scene, const SessionMeta& meta);
  /// The session of `id`: the live one, or reopened from disk (the journal replayed). Null when
  /// there is no such scene (or `id` is not an id). Errors: the scene's files are unreadable or
  /// its journal no longer applies (the KB changed).
  kb::Result<std::shared_ptr<StudioSession>> find(const std::string& id);
  /// Forgets a scene, in memory and on disk. False when there was none.
  bool remove(const std::string& id);
  /// Rewrites every live session's ID/scene.json (commands update only the journal, which is
  /// what makes them durable; scene.json is brought up to date when a session is let go).
  void flush();
  /// Flushes.
  ~SceneStore();

  size_t liveCount() const;
  const std::string& dir() const { return dir_; }

 private:
  SceneStore(EnginePool& pool, std::string dir, SceneStoreOptions options)
      : pool_(pool), dir_(std::move(dir)), options_(options) {}
  kb::Result<std::shared_ptr<StudioSession>> openSession(const std::string& id, SessionMeta meta);
  void remember(const std::shared_ptr<StudioSession>& session);

  EnginePool& pool_;
  std::string dir_;
  SceneStoreOptions options_;
  mutable std::mutex mutex_;  ///< Guards live_.
  std::mutex load_mutex_;     ///< One reopening from disk at a time.
  std::map<std::string, std::shared_ptr<StudioSession>> live_;
};

}  // namespace generate::serve
