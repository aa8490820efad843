// Model checks (see model_check.h): a few prior queries per model; the whole library of
// about 700 models is checked in well under a second, so it runs on every KB write.
#include "kbuild/model_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kb/json_lists.h"
#include "kb/sqlite_db.h"

namespace kbuild {

namespace {

constexpr double kMinHungShare = 0.2;      // the metric's threshold for wall misuse
constexpr double kMinStandingShare = 0.1;
constexpr double kMinSideShare = 0.05;
constexpr double kHungElevation_m = 0.3;

std::string metres(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m", v);
  return text;
}

std::string percent(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f%%", 100 * v);
  return text;
}

bool hangs(const kb::ModelRecord& m) {
  return m.wall_piece || (m.elevation_m >= kHungElevation_m && !m.door_or_window);
}

double largestExtent(const kb::ModelRecord& m) { return std::max({m.size_m.x, m.size_m.y, m.size_m.z}); }

// Why the model does not fit `category`, or "" when it does. `checked` is set when any prior
// was informative (a corpus size or enough support observations).
std::string misfit(const kb::ModelRecord& m, const std::string& category, const kb::Priors& priors,
                   const kb::Taxonomy& taxonomy, bool& checked) {
  const double largest = largestExtent(m);
  if (auto s = priors.size(category); s && s->source == "corpus") {
    checked = true;
    const double lo = 0.5 * s->p10, hi = 2 * s->p90;
    if (largest < lo || largest > hi) {
      return "largest extent " + metres(largest) + " is outside [" + metres(lo) + ", " + metres(hi) +
             "] of the corpus sizes of '" + s->backoff.used + "' (" + std::to_string(s->n) + " objects)";
    }
    // Heights only where the row is one kind of thing (a leaf): a "telephone" row holds
    // mobile phones lying flat as well.
    if (s->backoff.level == 0 && s->n >= priors.k() && s->height_m > 0 && taxonomy.children(category).empty()) {
      const double ratio = m.size_m.z / s->height_m;
      if ((ratio < 0.2 || ratio > 5) && std::abs(m.size_m.z - s->height_m) > 0.1) {
        return "height " + metres(m.size_m.z) + " is far from the mean height " + metres(s->height_m) +
               " of '" + category + "' in the corpora";
      }
    }
  }
  // Hanging from the category's own observations only: a parent's mix (radiators for every
  // "heater", textiles for curtains) says little about it.
  kb::PriorAnswer parents = priors.supportParents(category);
  if (parents.backoff.level == 0 && parents.backoff.observations >= priors.k()) {
    checked = true;
    double hung = 0;
    for (const kb::WeightedItem& item : parents.items) {
      if (item.name == "wall" || item.name == "ceiling") hung += item.probability;
    }
    if (hangs(m) && hung < kMinHungShare) {
      return "it hangs (" + std::string(m.wall_piece ? "a wall piece" : "elevation " + metres(m.elevation_m)) +
             "), but only " + percent(hung) + " of '" + parents.backoff.used + "' hang on walls or ceilings";
    }
    if (!hangs(m) && 1 - hung < kMinStandingShare) {
      return "it stands, but only " + percent(1 - hung) + " of '" + parents.backoff.used + "' stand";
    }
  }
  return "";
}

// Every category below `category`, nearest first.
std::vector<std::string> descendants(const std::string& category, const kb::Taxonomy& taxonomy) {
  std::vector<std::string> out, frontier{category};
  while (!frontier.empty()) {
    std::vector<std::string> next;
    for (const std::string& c : frontier) {
      for (const std::string& child : taxonomy.children(c)) {
        out.push_back(child);
        next.push_back(child);
      }
    }
    frontier = std::move(next);
  }
  return out;
}

}  // namespace

ModelFit checkModel(const kb::ModelRecord& m, const kb::Priors& priors, const kb::Taxonomy& taxonomy) {
  const std::string named = m.named_category.empty() ? m.category : m.named_category;
  ModelFit fit{named, "", "", m.attachment};
  bool checked = false;
  std::string why = misfit(m, named, priors, taxonomy, checked);
  if (why.empty()) {
    fit.fit = checked ? "ok" : "";
  } else {
    // A more specific curated category the corpora know, whose middle 80% of sizes holds
    // the model, nearest in median size.
    double best = 1e300;
    for (const std::string& d : descendants(named, taxonomy)) {
      const kb::CategoryInfo* info = taxonomy.find(d);
      if (info == nullptr || info->origin == "wordnet") continue;
      bool d_checked = false;
      if (!misfit(m, d, priors, taxonomy, d_checked).empty() || !d_checked) continue;
      auto s = priors.size(d);
      if (!s || s->source != "corpus" || s->backoff.used != d) continue;
      if (largestExtent(m) < s->p10 || largestExtent(m) > s->p90) continue;
      const double distance = std::abs(std::log(largestExtent(m) / std::max(1e-3, s->p50)));
      if (distance < best) {
        best = distance;
        fit.category = d;
      }
    }
    if (fit.category != named) {
      fit.fit = "recategorised";
      fit.note = "not '" + named + "': " + why;
    } else {
      fit.fit = "kept out";
      fit.note = why;
    }
  }
  // The side that touches the support, for standing models.
  if (fit.fit != "kept out" && !hangs(m)) {
    kb::PriorAnswer sides = priors.attachmentSides(fit.category);
    if (sides.backoff.observations >= priors.k() && !sides.items.empty()) {
      double share = 0;
      for (const kb::WeightedItem& item : sides.items) {
        if (item.name == kb::sideName(m.attachment)) share = item.probability;
      }
      if (share < kMinSideShare) {
        if (auto side = kb::sideFromName(sides.items.front().name)) {
          fit.attachment = *side;
          fit.note += std::string(fit.note.empty() ? "" : "; ") + "attachment " + kb::sideName(m.attachment) +
                      " -> " + kb::sideName(*side) + " (" + percent(share) + " of '" + sides.backoff.used +
                      "' touch their support with the " + kb::sideName(m.attachment) + ")";
        }
      }
    }
  }
  return fit;
}

kb::Result<ModelCheckCounts> applyModelChecks(kb::Database& db, const kb::Taxonomy& taxonomy) {
  ModelCheckCounts counts;
  auto loaded = kb::Priors::load(db, taxonomy);
  if (!loaded) return loaded.error();
  const kb::Priors& priors = **loaded;

  auto read = db.prepare(
      "SELECT id, category, named_category, width_m, depth_m, height_m, elevation_m, door_or_window, "
      "wall_piece, attachment FROM models ORDER BY id");
  if (!read) return read.error();
  std::vector<kb::ModelRecord> models;
  for (auto row = read->step();; row = read->step()) {
    if (!row) return row.error();
    if (!row.value()) break;
    kb::ModelRecord m;
    m.id = read->text(0);
    m.category = read->text(1);
    m.named_category = read->text(2);
    m.size_m = {read->real(3), read->real(4), read->real(5)};
    m.elevation_m = read->real(6);
    m.door_or_window = read->integer(7) != 0;
    m.wall_piece = read->integer(8) != 0;
    m.attachment = kb::sideFromName(read->text(9)).value_or(kb::Side::Bottom);
    models.push_back(std::move(m));
  }

  auto update = db.prepare(
      "UPDATE models SET category = ?, named_category = ?, fit = ?, fit_note = ?, attachment = ? WHERE id = ?");
  if (!update) return update.error();
  auto search = db.prepare("UPDATE model_search SET category = ?, lineage = ? WHERE id = ?");
  if (!search) return search.error();
  for (const kb::ModelRecord& m : models) {
    const std::string named = m.named_category.empty() ? m.category : m.named_category;
    const ModelFit fit = priors.empty() ? ModelFit{named, "", "", m.attachment} : checkModel(m, priors, taxonomy);
    if (fit.fit == "ok") ++counts.ok;
    else if (fit.fit == "recategorised") ++counts.recategorised;
    else if (fit.fit == "kept out") ++counts.kept_out;
    else ++counts.unchecked;
    update->bind(1, fit.category).bind(2, named).bind(3, fit.fit).bind(4, fit.note);
    update->bind(5, std::string(kb::sideName(fit.attachment))).bind(6, m.id);
    if (kb::Status s = update->run(); !s) return s.error();
    if (fit.category != m.category) {
      std::string lineage;
      for (const std::string& up : taxonomy.lineage(fit.category)) lineage += (lineage.empty() ? "" : " ") + up;
      search->bind(1, fit.category).bind(2, lineage).bind(3, m.id);
      if (kb::Status s = search->run(); !s) return s.error();
    }
  }
  return counts;
}

}  // namespace kbuild
