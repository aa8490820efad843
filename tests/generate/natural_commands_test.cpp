// The natural command set (tests/data/edit_commands.jsonl, issue 14): commands as people type
// them, each applied alone to a scene generated from a description with a fixed seed over the
// real KB (build/kb/real.kb or $SCENESEER_REAL_KB), and judged by its expected effect written
// from the English before the editor ran on it: metrics.md predicates between categories,
// counts, colours and materials, turns, distances, "nothing else moved", or "refused".
//
// The test prints the share done as meant (and, with NATURAL_COMMANDS_VERBOSE=1, every command
// that missed and why) and asserts a floor a little below the share reached, so a regression
// fails it. Scenes are generated once per (text, seed) and every command starts from a copy.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "generate/editor.h"
#include "generate/generator.h"
#include "generate/layout.h"
#include "generate/lexicon.h"
#include "generate/object_resolution.h"
#include "generate/relations.h"
#include "generate/scene_geometry.h"
#include "generate/text_parser.h"
#include "kb/default_paths.h"
#include "kb/knowledge_base.h"
#include "generate/real_kb.h"

namespace {

namespace fs = std::filesystem;
using generate::Scene;
using generate::SceneObject;
using nlohmann::json;

using NaturalKb = kbtest::RealKb;

/// The KB from the three real corpora ($SCENESEER_REAL_KB or real.kb beside the default KB).
NaturalKb& naturalKb() {
  static NaturalKb* shared = [] {
    const char* env = std::getenv("SCENESEER_REAL_KB");
    const std::string path =
        env && *env ? std::string(env) : (fs::path(kb::defaultKbPath()).parent_path() / "real.kb").string();
    NaturalKb* r = kbtest::openRealKb(path);
    if (!r->kb && !fs::exists(path)) r->why_not = "needs " + path + " (scripts/test.sh builds it from ../shared/corpora)";
    return r;
  }();
  return *shared;
}

/// One command applied: the scenes before and after, or the refusal.
struct Outcome {
  const Scene* before = nullptr;
  Scene after;
  bool applied = false;
  std::string error;
  std::vector<std::string> added, messages;
};

double turnDeg(double a, double b) { return std::remainder(a - b, 2 * kb::kPi) * 180 / kb::kPi; }

double horizontal(const SceneObject& a, const SceneObject& b) {
  return std::hypot(a.position_m.x - b.position_m.x, a.position_m.y - b.position_m.y);
}

kb::Vec2 roomCentre(const Scene& s) {
  double x = 0, y = 0;
  for (const kb::Vec2& v : s.room.polygon) {
    x += v.x;
    y += v.y;
  }
  const double n = std::max<size_t>(1, s.room.polygon.size());
  return {x / n, y / n};
}

/// Judges the expectations of one command. Returns "" when every one holds, else what failed.
class Judge {
 public:
  explicit Judge(const Outcome& o) : o_(o), kb_(*naturalKb().kb) {}

  std::string check(const json& expect) {
    if (expect.contains("refused")) {
      if (o_.applied) return "applied, but should have been refused";
      const std::string has = expect.value("error_has", std::string());
      return o_.error.find(has) == std::string::npos ? "the refusal does not name " + has : "";
    }
    // Where the words allow it ("rotate the bed" against a wall), a refusal that says why is
    // as meant.
    if (!o_.applied) return expect.value("or_refused", false) ? "" : "refused: " + o_.error;
    auto g = generate::sceneGeometry(o_.after, &kb_);
    if (!g) return g.error().message;
    g_ = &*g;
    for (const json& e : expect["expect"]) {
      std::string why = one(e);
      if (!why.empty()) return e.dump() + ": " + why;
    }
    return "";
  }

 private:
  std::string category(const std::string& word) const {
    auto r = kb_.taxonomy().resolve(word);
    return r ? *r : word;
  }
  bool answers(const SceneObject& o, const std::string& word) const {
    return generate::categoryAnswers(kb_.taxonomy(), o.category, category(word)) || o.label == word;
  }
  /// Instances after the command: "X" all of X, "new:X" the added ones, "changed:X" those whose
  /// placement or model changed.
  std::vector<const SceneObject*> pick(const std::string& selector) const {
    std::string word = selector, mode;
    if (auto colon = selector.find(':'); colon != std::string::npos) {
      mode = selector.substr(0, colon);
      word = selector.substr(colon + 1);
    }
    std::vector<const SceneObject*> out;
    for (const SceneObject& o : o_.after.objects) {
      if (!answers(o, word)) continue;
      const SceneObject* was = o_.before->find(o.id);
      if (mode == "new" && was && was->model_id == o.model_id) continue;
      if (mode == "changed" && was && !changed(*was, o)) continue;
      out.push_back(&o);
    }
    return out;
  }
  static bool changed(const SceneObject& a, const SceneObject& b) {
    return horizontal(a, b) > 1e-6 || std::abs(a.position_m.z - b.position_m.z) > 1e-6 ||
           std::abs(turnDeg(a.yaw_rad, b.yaw_rad)) > 1e-4 || a.model_id != b.model_id ||
           std::abs(a.size_m.x - b.size_m.x) > 1e-6 || std::abs(a.size_m.z - b.size_m.z) > 1e-6 ||
           a.support_parent != b.support_parent || a.tint_colour != b.tint_colour ||
           a.tint_material != b.tint_material;
  }
  int countBefore(const std::string& word) const {
    int n = 0;
    for (const SceneObject& o : o_.before->objects) n += answers(o, word);
    return n;
  }
  bool hasWord(const SceneObject& o, const std::string& w, bool colour) const {
    if ((colour ? o.tint_colour : o.tint_material) == w) return true;
    for (const std::string& a : o.attributes)
      if (a == w) return true;
    if (o.model_id.empty()) return false;
    auto m = kb_.model(o.model_id);
    if (!m || !m->has_value()) return false;
    const auto& words = colour ? m->value().colours : m->value().materials;
    // Any of the model's analysed words, as metrics.md's attribute accuracy reads them.
    return std::find(words.begin(), words.end(), w) != words.end();
  }

  std::string one(const json& e) {
    const auto str = [&](const char* k) { return e.value(k, std::string()); };
    if (e.contains("count")) {
      const int now = static_cast<int>(pick(str("count")).size());
      if (e.contains("at_least"))
        return now - countBefore(str("count")) >= e["at_least"].get<int>() ? "" : "too few added";
      const int want = e.contains("delta") ? countBefore(str("count")) + e["delta"].get<int>()
                                           : e["n"].get<int>();
      return now == want ? "" : "count " + std::to_string(now) + ", wanted " + std::to_string(want);
    }
    if (e.contains("rel")) {
      std::vector<int> as, bs;
      for (auto* o : pick(str("a"))) as.push_back(g_->indexOf(o->id));
      if (e.contains("b"))
        for (auto* o : pick(str("b"))) bs.push_back(g_->indexOf(o->id));
      if (as.empty() || (e.contains("b") && bs.empty())) return "no such objects";
      // Any pair: some instance of a stands so to some instance of b.
      for (int a : as) {
        if (bs.empty()) {
          auto h = generate::relationHolds(*g_, str("rel"), {a}, {});
          if (h && *h) return "";
          continue;
        }
        for (int b : bs) {
          if (a == b) continue;
          auto h = generate::relationHolds(*g_, str("rel"), {a}, {b});
          if (h && *h) return "";
        }
      }
      return "does not hold";
    }
    if (e.contains("turned")) {
      const double want = e.value("deg", 0.0);
      for (auto* o : pick(str("turned"))) {
        const SceneObject* was = o_.before->find(o->id);
        if (!was) continue;
        const double t = std::abs(turnDeg(o->yaw_rad, was->yaw_rad));
        if (want == 0 ? t > 10 : std::abs(t - std::abs(want)) < 5) return "";
      }
      return "no instance turned so";
    }
    if (e.contains("still")) {
      // Turned or recoloured in place: each instance within 0.3 m and on the same support.
      for (auto* o : pick(str("still"))) {
        const SceneObject* was = o_.before->find(o->id);
        if (!was) continue;
        if (horizontal(*o, *was) > e.value("within_m", 0.3)) return o->id + " moved away";
        if (o->support_parent != was->support_parent) return o->id + " changed support";
        if (e.value("yaw", false) && std::abs(turnDeg(o->yaw_rad, was->yaw_rad)) > 5)
          return o->id + " turned";
      }
      return "";
    }
    if (e.contains("moved")) {
      const double lo = e.value("min_m", 0.05), hi = e.value("max_m", 100.0);
      for (auto* o : pick(str("moved"))) {
        const SceneObject* was = o_.before->find(o->id);
        if (!was) continue;
        const double d = horizontal(*o, *was);
        if (d >= lo && d <= hi) return "";
      }
      return "no instance moved by that much";
    }
    if (e.contains("dir")) {
      const generate::ViewAxes v = generate::viewAxes(*o_.before->camera);
      const std::string d = str("is");
      for (auto* o : pick(str("dir"))) {
        const SceneObject* was = o_.before->find(o->id);
        if (!was) continue;
        const double dx = o->position_m.x - was->position_m.x,
                     dy = o->position_m.y - was->position_m.y;
        const double r = dx * v.right.x + dy * v.right.y, f = dx * v.forward.x + dy * v.forward.y;
        if ((d == "left" && r < -0.05) || (d == "right" && r > 0.05) || (d == "back" && f > 0.05) ||
            (d == "front" && f < -0.05))
          return "";
      }
      return "no instance moved " + d;
    }
    if (e.contains("colour") || e.contains("material")) {
      const bool colour = e.contains("colour");
      for (auto* o : pick(str(colour ? "colour" : "material")))
        if (hasWord(*o, str("is"), colour)) return "";
      return "none is " + str("is");
    }
    if (e.contains("near_centre")) {
      const kb::Vec2 c = roomCentre(o_.after);
      for (auto* o : pick(str("near_centre"))) {
        if (std::hypot(o->position_m.x - c.x, o->position_m.y - c.y) <= e.value("within_m", 0.6))
          return "";
      }
      return "not near the room's centre";
    }
    if (e.contains("in_corner")) {
      for (auto* o : pick(str("in_corner"))) {
        for (const kb::Vec2& v : o_.after.room.polygon) {
          const kb::OrientedBox b = o->box();
          double best = 1e9;
          for (const kb::Vec2& f : b.footprint())
            best = std::min(best, std::hypot(f.x - v.x, f.y - v.y));
          if (best < 0.6) return "";
        }
      }
      return "not in a corner";
    }
    if (e.contains("surface_centre")) {
      for (auto* o : pick(str("surface_centre"))) {
        const SceneObject* p = o_.after.find(o->support_parent);
        if (!p || !answers(*p, str("of"))) continue;
        if (horizontal(*o, *p) <= e.value("within_m", 0.15)) return "";
      }
      return "not at the centre of the " + str("of");
    }
    if (e.contains("closer") || e.contains("further")) {
      const bool closer = e.contains("closer");
      const auto refs = pick(str("to"));
      for (auto* o : pick(str(closer ? "closer" : "further"))) {
        const SceneObject* was = o_.before->find(o->id);
        if (!was) continue;
        for (auto* r : refs) {
          const double now = horizontal(*o, *r), then = horizontal(*was, *r);
          if (closer ? now < then - 0.05 : now > then + 0.05) return "";
        }
      }
      return closer ? "not closer" : "not further";
    }
    if (e.contains("scaled")) {
      const double xy = e.value("xy", 1.0), z = e.value("z", 1.0), tol = e.value("tol", 0.08);
      for (auto* o : pick(str("scaled"))) {
        const SceneObject* was = o_.before->find(o->id);
        if (!was) continue;
        const double fx = o->size_m.x / was->size_m.x, fz = o->size_m.z / was->size_m.z;
        const bool lower = e.value("xy_below", false);
        if ((lower ? fx < 1 - tol : std::abs(fx - xy) <= tol * xy) && std::abs(fz - z) <= tol * z)
          return "";
      }
      return "no instance scaled so";
    }
    if (e.contains("kept_place")) {
      // A replacement: a new instance where an instance that is gone stood, turned the same way,
      // on the same support.
      for (const SceneObject& was : o_.before->objects) {
        const SceneObject* same = o_.after.find(was.id);
        if (!answers(was, str("kept_place")) || (same && same->model_id == was.model_id)) continue;
        for (auto* now : pick("new:" + str("as"))) {
          if (horizontal(*now, was) <= 0.1 && std::abs(turnDeg(now->yaw_rad, was.yaw_rad)) <= 5 &&
              now->support_parent == was.support_parent)
            return "";
        }
      }
      return "no new " + str("as") + " where the " + str("kept_place") + " was";
    }
    if (e.contains("view_side")) {
      // Bare "on the left", "at the back": the side of the room's centre in the view.
      const generate::ViewAxes v = generate::viewAxes(*o_.before->camera);
      const kb::Vec2 c = roomCentre(o_.after);
      const std::string d = str("is");
      for (auto* o : pick(str("view_side"))) {
        const double dx = o->position_m.x - c.x, dy = o->position_m.y - c.y;
        const double r = dx * v.right.x + dy * v.right.y, f = dx * v.forward.x + dy * v.forward.y;
        if ((d == "left" && r < 0) || (d == "right" && r > 0) || (d == "back" && f > 0) ||
            (d == "front" && f < 0))
          return "";
      }
      return "not on the " + d;
    }
    if (e.contains("message_has")) {
      for (const std::string& m : o_.messages)
        if (m.find(str("message_has")) != std::string::npos) return "";
      return "no message says " + str("message_has");
    }
    if (e.contains("only")) {
      // Nothing else moved: objects of other categories, and not resting on a changed one,
      // are where they were.
      std::vector<std::string> words = e["only"].get<std::vector<std::string>>();
      for (const SceneObject& was : o_.before->objects) {
        bool listed = false;
        for (const std::string& w : words) listed = listed || answers(was, w);
        if (listed) continue;
        bool carried = false;
        for (std::string p = was.support_parent; !p.empty();) {
          const SceneObject* parent = o_.before->find(p);
          if (!parent) break;
          for (const std::string& w : words) carried = carried || answers(*parent, w);
          p = parent->support_parent;
        }
        if (carried) continue;
        const SceneObject* now = o_.after.find(was.id);
        if (!now) return was.id + " disappeared";
        if (horizontal(*now, was) > 1e-6 || std::abs(now->position_m.z - was.position_m.z) > 1e-6 ||
            std::abs(turnDeg(now->yaw_rad, was.yaw_rad)) > 1e-4)
          return was.id + " moved";
      }
      return "";
    }
    return "unknown expectation";
  }

  const Outcome& o_;
  const kb::KnowledgeBase& kb_;
  const generate::SceneGeometry* g_ = nullptr;
};

struct SetResult {
  int total = 0, met = 0, refused_ok = 0;
  std::vector<std::string> misses;
};

/// Runs every `every`-th command of the set (1: all of it).
SetResult runSet(int every) {
  NaturalKb& r = naturalKb();
  std::map<std::string, Scene> scenes;
  std::map<std::string, json> defined;
  std::ifstream in(std::string(SCENESEER_TEST_DATA_DIR) + "/edit_commands.jsonl");
  EXPECT_TRUE(in.good()) << "tests/data/edit_commands.jsonl is missing";
  SetResult result;
  std::string line;
  int number = 0, commands = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    json j = json::parse(line, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << "edit_commands.jsonl:" << number << " is not JSON";
    if (j.is_discarded()) continue;
    if (j.contains("define")) {
      defined[j["define"]] = j;
      continue;
    }
    if (commands++ % every != 0) continue;
    const std::string key = j["scene"];
    if (!scenes.count(key)) {
      const json& d = defined.at(key);
      auto parsed = r.parser->parse(d["text"].get<std::string>());
      generate::GenerateOptions options;
      options.seed = d["seed"].get<long long>();
      auto scene = generate::generateScene(*parsed, d["text"], *r.kb, options);
      EXPECT_TRUE(scene.ok()) << d["text"];
      scenes[key] = scene ? *scene : Scene{};
      if (!scenes[key].camera) scenes[key].camera = generate::generationCamera(scenes[key].room);
    }
    generate::Editor editor(*r.kb, *r.parser, scenes[key], generate::EditorOptions{});
    Outcome o;
    o.before = &editor.scene();
    Scene before = editor.scene();
    o.before = &before;
    // An exception out of the editor is a bug: it counts as a miss, and the set goes on.
    try {
      auto step = editor.apply(j["command"].get<std::string>());
      o.applied = step.ok();
      if (step) {
        o.added = step->added;
        o.messages = step->messages;
      } else {
        o.error = step.error().message;
      }
    } catch (const std::exception& ex) {
      o.error = std::string("exception: ") + ex.what();
      ADD_FAILURE() << j["command"] << " threw " << ex.what();
    }
    o.after = editor.scene();
    ++result.total;
    std::string why = Judge(o).check(j);
    if (o.error.rfind("exception", 0) == 0) why = o.error;
    if (why.empty()) {
      ++result.met;
      if (j.contains("refused")) ++result.refused_ok;
    } else {
      result.misses.push_back("line " + std::to_string(number) + " [" + key + "] \"" +
                              j["command"].get<std::string>() + "\": " + why);
    }
  }
  return result;
}

void report(const char* what, const SetResult& r, double secs) {
  const double share = r.total ? static_cast<double>(r.met) / r.total : 0;
  std::cout << what << ": " << r.met << " of " << r.total << " done as meant ("
            << static_cast<int>(std::lround(share * 1000)) / 10.0 << "%), " << secs << " s\n";
  if (const char* v = std::getenv("NATURAL_COMMANDS_VERBOSE"); v && *v == '1') {
    for (const std::string& m : r.misses) std::cout << "  miss: " << m << "\n";
  }
}

double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Every twentieth command of the set ($NATURAL_COMMANDS_EVERY to change it), so that CI
// stays quick (about 3 s); the floor is a little below the share reached when it was last
// raised (docs/editing.md gives the figures).
TEST(NaturalCommands, ASampleOfTheSetIsDoneAsMeant) {
  if (!naturalKb().kb) GTEST_SKIP() << "SKIPPED: " << naturalKb().why_not;
  const auto start = std::chrono::steady_clock::now();
  const char* every = std::getenv("NATURAL_COMMANDS_EVERY");
  SetResult r = runSet(every && std::atoi(every) > 0 ? std::atoi(every) : 20);
  report("natural command sample", r, seconds(start));
  ASSERT_GE(r.total, 12);
  EXPECT_GE(static_cast<double>(r.met) / r.total, 0.78);  // 12 of 14 when last raised
}

// The whole set (about a minute): run with --gtest_also_run_disabled_tests
// --gtest_filter='NaturalCommands.*Whole*' to print the share done as meant.
TEST(NaturalCommands, DISABLED_TheWholeSetIsDoneAsMeant) {
  if (!naturalKb().kb) GTEST_SKIP() << "SKIPPED: " << naturalKb().why_not;
  const auto start = std::chrono::steady_clock::now();
  SetResult r = runSet(1);
  report("natural command set", r, seconds(start));
  EXPECT_GE(r.total, 200);
  EXPECT_GE(static_cast<double>(r.met) / r.total, 0.85);
}

}  // namespace
