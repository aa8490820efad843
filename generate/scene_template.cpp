// Names of relations and operations, and the small lookups of the template types.
#include <array>
#include <utility>

#include "generate/operation.h"
#include "generate/parsed_text.h"
#include "generate/scene_template.h"

namespace generate {

namespace {
constexpr std::array<std::pair<Relation, const char*>, 14> kRelations = {{
    {Relation::On, "on"},
    {Relation::Under, "under"},
    {Relation::Above, "above"},
    {Relation::Inside, "inside"},
    {Relation::NextTo, "next_to"},
    {Relation::Near, "near"},
    {Relation::LeftOf, "left_of"},
    {Relation::RightOf, "right_of"},
    {Relation::InFrontOf, "in_front_of"},
    {Relation::Behind, "behind"},
    {Relation::Facing, "facing"},
    {Relation::Around, "around"},
    {Relation::AgainstWall, "against_wall"},
    {Relation::OnWall, "on_wall"},
}};
constexpr std::array<std::pair<OperationKind, const char*>, 7> kOperations = {{
    {OperationKind::Select, "select"},
    {OperationKind::LookAt, "look_at"},
    {OperationKind::Insert, "insert"},
    {OperationKind::Remove, "remove"},
    {OperationKind::Replace, "replace"},
    {OperationKind::Move, "move"},
    {OperationKind::Scale, "scale"},
}};
}  // namespace

const char* relationName(Relation relation) {
  for (const auto& [r, name] : kRelations) {
    if (r == relation) return name;
  }
  return "near";
}

std::optional<Relation> relationFromName(const std::string& name) {
  for (const auto& [r, n] : kRelations) {
    if (name == n) return r;
  }
  return std::nullopt;
}

bool isUnary(Relation relation) { return relation == Relation::AgainstWall || relation == Relation::OnWall; }

const char* operationName(OperationKind kind) {
  for (const auto& [k, name] : kOperations) {
    if (k == kind) return name;
  }
  return "select";
}

std::optional<OperationKind> operationFromName(const std::string& name) {
  for (const auto& [k, n] : kOperations) {
    if (name == n) return k;
  }
  return std::nullopt;
}

const ObjectSpec* SceneTemplate::find(const std::string& id) const {
  for (const auto& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

const ObjectSpec* ParsedText::findObject(const std::string& id) const {
  if (const ObjectSpec* o = scene.find(id)) return o;
  for (const auto& op : operations) {
    for (const auto& t : op.targets) {
      if (t.id == id) return &t;
    }
    for (const auto& r : op.references) {
      if (r.id == id) return &r;
    }
    if (op.replacement && op.replacement->id == id) return &*op.replacement;
  }
  return nullptr;
}

}  // namespace generate
