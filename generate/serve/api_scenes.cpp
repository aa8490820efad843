// The scene routes of the API (docs/api.md): POST /api/scenes generates samples, each a new
// session; /api/scenes/ID... reads a scene (JSON, GLB, preview, session state) and changes it
// (commands, undo, redo, direct placements). Locks: the session's mutex for the whole request,
// then its engine's mutex around anything that reads the KB.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <thread>

#include "api_impl.h"
#include "generate/conditions.h"
#include "generate/edit_operations.h"
#include "generate/generator.h"
#include "generate/parse_output.h"
#include "generate/render_preview.h"
#include "generate/scene_glb.h"
#include "generate/scene_json.h"

namespace generate::serve {

namespace {

std::string trimmed(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

/// A 400 naming the first field of `body` not in `known`, or nullopt.
std::optional<HttpResponse> unknownField(const Json& body, std::initializer_list<const char*> known) {
  for (const auto& [key, value] : body.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      return errorResponse(400, "unknown field '" + key + "' (the fields are " + list + ")");
    }
  }
  return std::nullopt;
}

Json cameraJson(const Camera& c) {
  return {{"position", {c.position.x, c.position.y, c.position.z}},
          {"target", {c.target.x, c.target.y, c.target.z}},
          {"up", {c.up.x, c.up.y, c.up.z}},
          {"fov_deg", c.fov_deg}};
}

Json sessionJson(StudioSession& s) {
  const Editor& e = s.edit().editor();
  return {{"id", s.id()},
          {"version", s.version},
          {"undo_depth", e.undoDepth()},
          {"redo_depth", e.redoDepth()},
          {"history", e.history()},
          {"selection", e.state().selection},
          {"camera", cameraJson(e.state().camera)},
          {"objects", e.scene().objects.size()},
          {"text", s.meta().text},
          {"seed", s.meta().seed},
          {"condition", s.meta().condition},
          {"sample", s.meta().sample}};
}

/// The step of an applied command, with the session's new state.
HttpResponse stepResponse(const EditStep& step, StudioSession& s) {
  // The fields of editStepJson(), built here so that text the editor echoes (words the user
  // typed) is written with invalid UTF-8 replaced rather than thrown on.
  Json j = {{"ok", true},
            {"command", step.command},
            {"messages", step.messages},
            {"added", step.added},
            {"removed", step.removed},
            {"changed", step.changed},
            {"selection", step.selection},
            {"camera_changed", step.camera_changed}};
  const Editor& e = s.edit().editor();
  j["version"] = s.version;
  j["undo_depth"] = e.undoDepth();
  j["redo_depth"] = e.redoDepth();
  if (step.camera_changed) j["camera"] = cameraJson(e.state().camera);
  return jsonResponse(200, j);
}

/// Applies a command to a session whose mutex the caller holds. `changes_scene` false for a
/// selection, which leaves the scene's version (and so the cached GLB) as it was.
HttpResponse applyCommand(StudioSession& s, const std::string& command, int refused_status,
                          bool changes_scene = true) {
  // Undo, redo and a selection swap states the editor already holds: no KB, so no engine lock
  // (they never wait behind another session's layout).
  const bool needs_kb = command != "undo" && command != "redo" && !parseSelectionCommand(command);
  using Clock = std::chrono::steady_clock;
  const auto asked = Clock::now();
  Clock::time_point started;
  kb::Result<EditStep> step = [&] {
    std::unique_lock<std::mutex> engine(s.engine().mutex, std::defer_lock);
    if (needs_kb) engine.lock();
    started = Clock::now();
    return s.edit().apply(command);
  }();
  // How long the command waited for its engine and how long it took (editor and journal).
  auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
  char timing[96];
  std::snprintf(timing, sizeof timing, "wait;dur=%.2f, apply;dur=%.2f", ms(started - asked), ms(Clock::now() - started));
  HttpResponse r = step ? (changes_scene ? (++s.version, stepResponse(*step, s)) : stepResponse(*step, s))
                        : jsonResponse(refused_status,
                                       Json{{"ok", false}, {"command", command}, {"error", step.error().message}});
  r.headers.push_back({"Server-Timing", timing});
  return r;
}

/// A JSON integer field, or the 400 to answer.
std::optional<HttpResponse> integerField(const Json& body, const char* name, long long lo, long long hi,
                                         long long& out) {
  if (!body.contains(name)) return std::nullopt;
  const Json& v = body[name];
  if (!v.is_number_integer()) return errorResponse(400, std::string("'") + name + "' must be an integer");
  const long long x = v.is_number_unsigned() ? static_cast<long long>(std::min<uint64_t>(v.get<uint64_t>(), 1ULL << 62))
                                             : v.get<long long>();
  if (x < lo || x > hi)
    return errorResponse(400, std::string("'") + name + "' must be between " + std::to_string(lo) + " and " +
                                  std::to_string(hi));
  out = x;
  return std::nullopt;
}

Json sampleJson(StudioSession& s) {
  const Scene& scene = s.edit().editor().scene();
  Json objects = Json::array();
  for (const SceneObject& o : scene.objects)
    objects.push_back({{"id", o.id}, {"category", o.category}, {"model_id", o.model_id}, {"support", o.support_parent}});
  const std::string base = "/api/scenes/" + s.id();
  return {{"id", s.id()},
          {"sample", s.meta().sample},
          {"seed", s.meta().seed},
          {"scene_type", scene.scene_type},
          {"objects", objects},
          {"warnings", scene.warnings},
          {"links",
           {{"scene", base}, {"glb", base + ".glb"}, {"preview", base + "/preview.png"}, {"session", base + "/session"}}}};
}

}  // namespace

HttpResponse StudioApi::Impl::createScenes(const HttpRequest& request) {
  // Phase: the request.
  Json body;
  if (auto bad = parseObjectBody(request, body)) return *bad;
  if (auto bad = unknownField(body, {"text", "seed", "samples", "condition"})) return *bad;
  if (!body.contains("text") || !body["text"].is_string())
    return errorResponse(400, "give the description as \"text\", e.g. {\"text\": \"There is a desk with a lamp.\"}");
  const std::string text = trimmed(body["text"].get<std::string>());
  if (text.empty()) return errorResponse(400, "the text is empty");
  if (text.size() > options.max_text_bytes)
    return errorResponse(413, "the text is " + std::to_string(text.size()) + " bytes; the studio takes at most " +
                                  std::to_string(options.max_text_bytes));
  long long seed = 1, samples = 1;
  if (auto bad = integerField(body, "seed", -(1LL << 53), 1LL << 53, seed)) return *bad;
  if (auto bad = integerField(body, "samples", 1, options.max_samples, samples)) return *bad;
  std::string condition_name = "full";
  if (body.contains("condition")) {
    if (!body["condition"].is_string()) return errorResponse(400, "'condition' must be a string");
    condition_name = body["condition"].get<std::string>();
  }
  const auto condition = conditionFromName(condition_name);
  if (!condition)
    return errorResponse(400, "unknown condition '" + condition_name + "' (basic, +sup, +sup+spat, +sup+prior, full, full+infer)");
  if (auto limited = takeHeavy(request, static_cast<double>(samples))) return *limited;

  // Phase: parse (thread-safe, needs no KB), then the samples, one engine each at a time.
  auto parsed = engines.engine(0).parser->parse(text);
  if (!parsed) return errorResponse(422, parsed.error().message);
  if (parsed->scene.objects.empty())
    return errorResponse(422, parsed->isCommand() ? "that reads as an edit command; describe a scene (\"There is a desk with a lamp.\")"
                                                  : "the text names no object to put in a scene");
  std::vector<std::optional<kb::Result<Scene>>> results(static_cast<size_t>(samples));
  std::atomic<int> next{0};
  auto work = [&](Engine& engine) {
    for (int k = next++; k < samples; k = next++) {
      GenerateOptions g;
      g.condition = *condition;
      g.seed = seed + k;
      g.kb_label = options.kb_label;
      std::lock_guard<std::mutex> lock(engine.mutex);
      results[static_cast<size_t>(k)] = generateScene(*parsed, text, *engine.kb, g);
    }
  };
  std::vector<std::thread> helpers;
  const size_t workers = std::min<size_t>(engines.size(), static_cast<size_t>(samples));
  for (size_t i = 1; i < workers; ++i) helpers.emplace_back(work, std::ref(engines.engine(i)));
  work(engines.engine(0));
  for (std::thread& t : helpers) t.join();

  // Phase: a session per sample.
  Json out_samples = Json::array(), failures = Json::array();
  for (long long k = 0; k < samples; ++k) {
    kb::Result<Scene>& r = *results[static_cast<size_t>(k)];
    if (!r) {
      failures.push_back({{"sample", k + 1}, {"error", r.error().message}});
      continue;
    }
    SessionMeta meta{text, seed + k, condition_name, static_cast<int>(k) + 1, 1};
    auto session = scenes.create(*r, meta);
    if (!session) return errorResponse(500, "the scene could not be stored: " + session.error().message);
    std::lock_guard<std::mutex> lock((*session)->mutex);
    out_samples.push_back(sampleJson(**session));
  }
  if (out_samples.empty()) return errorResponse(422, failures[0]["error"].get<std::string>());
  Json out = {{"text", text},
              {"parse", Json::parse(toJson(*parsed, -1))},
              {"understood", toText(*parsed)},
              {"samples", out_samples}};
  if (!failures.empty()) out["failures"] = failures;
  return jsonResponse(201, out);
}

HttpResponse StudioApi::Impl::sceneRoute(const HttpRequest& request, const std::vector<std::string>& seg) {
  std::string id = seg[2];
  const bool glb = seg.size() == 3 && id.size() > 4 && id.compare(id.size() - 4, 4, ".glb") == 0;
  if (glb) id.resize(id.size() - 4);
  auto found = scenes.find(id);
  if (!found) return errorResponse(409, "the scene cannot be reopened: " + found.error().message);
  std::shared_ptr<StudioSession> session = *found;
  if (!session) return errorResponse(404, "no scene '" + id.substr(0, 64) + "'");
  const std::string& m = request.method;
  const bool read = m == "GET" || m == "HEAD";
  const std::string what = seg.size() >= 4 ? seg[3] : "";

  if (seg.size() == 3 && m == "DELETE") {
    session.reset();
    scenes.remove(id);
    return HttpResponse{204, "application/json", "", {}};
  }
  if ((seg.size() == 3 || (seg.size() == 4 && (what == "session" || what == "preview.png"))) && !read)
    return errorResponse(405, "this resource is read with GET");
  if (seg.size() == 4 && (what == "commands" || what == "undo" || what == "redo") && m != "POST")
    return errorResponse(405, "POST to /" + what);
  if (seg.size() == 5 && what == "objects" && m != "PUT") return errorResponse(405, "PUT a position and yaw to move an object");
  if (seg.size() == 4 && what == "selection" && m != "PUT") return errorResponse(405, "PUT the selected ids");

  // Phase: body checks before taking the session.
  Json body;
  std::string command;
  if (what == "commands") {
    if (auto bad = parseObjectBody(request, body)) return *bad;
    if (auto bad = unknownField(body, {"command"})) return *bad;
    if (!body.contains("command") || !body["command"].is_string())
      return errorResponse(400, "give the command as \"command\", e.g. {\"command\": \"put a lamp on the table\"}");
    command = trimmed(body["command"].get<std::string>());
    if (command.empty()) return errorResponse(400, "the command is empty");
    if (command.size() > options.max_command_bytes)
      return errorResponse(413, "the command is " + std::to_string(command.size()) + " bytes; at most " +
                                    std::to_string(options.max_command_bytes));
  }
  std::optional<kb::Vec2> position;
  std::optional<double> yaw;
  if (what == "objects" && seg.size() == 5) {
    if (auto bad = parseObjectBody(request, body)) return *bad;
    if (auto bad = unknownField(body, {"position", "yaw"})) return *bad;
    if (body.contains("position")) {
      const Json& p = body["position"];
      if (!p.is_array() || p.size() < 2 || p.size() > 3 || !p[0].is_number() || !p[1].is_number())
        return errorResponse(400, "'position' must be [x, y] in metres (scene frame, +Z up)");
      position = kb::Vec2{p[0].get<double>(), p[1].get<double>()};
      if (!std::isfinite(position->x) || !std::isfinite(position->y) || std::abs(position->x) > 1e4 ||
          std::abs(position->y) > 1e4)
        return errorResponse(400, "'position' must be finite and within 10 km");
    }
    if (body.contains("yaw")) {
      if (!body["yaw"].is_number()) return errorResponse(400, "'yaw' must be a number of radians");
      yaw = body["yaw"].get<double>();
      if (!std::isfinite(*yaw) || std::abs(*yaw) > 1e3) return errorResponse(400, "'yaw' must be finite");
    }
    if (!position && !yaw) return errorResponse(400, "give 'position' [x, y], 'yaw' (radians) or both");
  }
  std::vector<std::string> selected;
  if (what == "selection" && seg.size() == 4) {
    if (auto bad = parseObjectBody(request, body)) return *bad;
    if (auto bad = unknownField(body, {"ids"})) return *bad;
    const Json& ids = body.contains("ids") ? body["ids"] : Json();
    if (!ids.is_array() || ids.size() > 200) return errorResponse(400, "'ids' must be an array of object ids (at most 200)");
    for (const Json& id : ids) {
      if (!id.is_string() || id.get<std::string>().empty() || id.get<std::string>().size() > 200 ||
          id.get<std::string>().find_first_of(" \t\r\n") != std::string::npos)
        return errorResponse(400, "'ids' must hold object ids");
      selected.push_back(id.get<std::string>());
    }
  }
  int width = 800, height = 600;
  if (what == "preview.png") {
    for (auto [name, field] : {std::pair{"w", &width}, std::pair{"h", &height}}) {
      const std::string v = request.param(name);
      if (v.empty()) continue;
      char* end = nullptr;
      const long x = std::strtol(v.c_str(), &end, 10);
      if (*end != '\0' || x < 16 || x > options.max_preview_px)
        return errorResponse(400, std::string("'") + name + "' must be a whole number of pixels from 16 to " +
                                      std::to_string(options.max_preview_px));
      *field = static_cast<int>(x);
    }
  }

  // Phase: the session.
  std::lock_guard<std::mutex> lock(session->mutex);
  EditSession& edit = session->edit();
  if (glb) {
    if (session->glb_version != session->version) {
      std::lock_guard<std::mutex> engine(session->engine().mutex);
      auto bytes = sceneGlbBytes(edit.editor().scene(), session->engine().kb.get());
      if (!bytes) return errorResponse(500, "the GLB could not be made: " + bytes.error().message);
      session->glb = std::move(bytes).value();
      session->glb_version = session->version;
    }
    return HttpResponse{200, "model/gltf-binary", session->glb, {}};
  }
  if (seg.size() == 3) {
    HttpResponse r{200, "application/json", sceneToJson(edit.editor().scene()), {}};
    r.headers.push_back({"X-Scene-Version", std::to_string(session->version)});
    return r;
  }
  if (seg.size() == 4 && what == "session") return jsonResponse(200, sessionJson(*session));
  if (seg.size() == 4 && what == "preview.png") {
    if (session->png_version != session->version || session->png_width != width || session->png_height != height) {
      if (auto limited = takeHeavy(request, 1)) return *limited;
      std::lock_guard<std::mutex> engine(session->engine().mutex);
      const Scene& scene = edit.editor().scene();
      RenderOptions render;
      render.threads = options.preview_threads;
      auto rgb = renderToRgb(scene, session->engine().kb.get(), edit.editor().state().camera, width, height, render);
      if (!rgb) return errorResponse(500, "the preview could not be rendered: " + rgb.error().message);
      auto png = encodePng(*rgb, width, height);
      if (!png) return errorResponse(500, "the preview could not be encoded: " + png.error().message);
      session->png = std::move(png).value();
      session->png_version = session->version;
      session->png_width = width;
      session->png_height = height;
    }
    return HttpResponse{200, "image/png", session->png, {}};
  }
  if (seg.size() == 4 && what == "commands") return applyCommand(*session, command, 422);
  if (seg.size() == 4 && (what == "undo" || what == "redo")) return applyCommand(*session, what, 409);
  if (seg.size() == 4 && what == "selection") return applyCommand(*session, selectionCommand(selected), 422, false);
  if (seg.size() == 5 && what == "objects") {
    const SceneObject* o = edit.editor().scene().find(seg[4]);
    if (!o) return errorResponse(404, "no object '" + seg[4].substr(0, 64) + "' in this scene");
    Placement p{o->id, o->position_m.x, o->position_m.y, o->yaw_rad};
    if (position) p.x_m = position->x, p.y_m = position->y;
    if (yaw) p.yaw_rad = std::remainder(*yaw, 2 * kb::kPi);
    return applyCommand(*session, placementCommand(p), 422);
  }
  return errorResponse(404, "no such scene resource: " + request.path.substr(0, 200));
}

}  // namespace generate::serve
