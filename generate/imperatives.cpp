// Folding operations into the template (see imperatives.h). Linear in the objects and
// constraints; ids are kept, so constraints of the description and of the commands that name
// one object agree.
#include "generate/imperatives.h"

#include <algorithm>
#include <string>

namespace generate {

namespace {

int idNumber(const std::string& id) { return id.size() > 1 ? std::atoi(id.c_str() + 1) : 0; }

bool isSupport(Relation r) {
  return r == Relation::On || r == Relation::Inside || r == Relation::Under ||
         r == Relation::OnWall;
}

class Folder {
 public:
  explicit Folder(ParsedText& parsed) : parsed_(parsed), scene_(parsed.scene) {}

  void fold(const Operation& op) {
    switch (op.kind) {
      case OperationKind::Insert:
        for (const auto& t : op.targets) add(t);
        addConstraints(op);
        break;
      case OperationKind::Move:
        for (const auto& t : op.targets) add(t);
        if (op.constraints.empty()) {
          note("the move in \"" + op.text +
               "\" says no place; in a description it changes nothing");
          return;
        }
        for (const auto& t : op.targets) forgetPlacement(t.id, op);
        addConstraints(op);
        break;
      case OperationKind::Scale:
        for (const auto& t : op.targets) {
          add(t);
          if (ObjectSpec* o = find(t.id)) o->attributes.size = op.factor >= 1 ? "big" : "small", o->attributes.size_word.clear();
        }
        break;
      case OperationKind::Replace:
        for (const auto& t : op.targets) replace(t, op);
        break;
      case OperationKind::Remove:
        for (const auto& t : op.targets) remove(t.id);
        break;
      case OperationKind::Select:
      case OperationKind::LookAt:
        for (const auto& t : op.targets) add(t);
        break;
    }
    note("read the command \"" + op.text + "\" as part of the description");
  }

  void finish() {
    std::stable_sort(
        scene_.objects.begin(), scene_.objects.end(),
        [](const ObjectSpec& a, const ObjectSpec& b) { return idNumber(a.id) < idNumber(b.id); });
  }

 private:
  ObjectSpec* find(const std::string& id) {
    for (auto& o : scene_.objects) {
      if (o.id == id) return &o;
    }
    return nullptr;
  }

  void add(const ObjectSpec& spec) {
    if (spec.category.empty() || find(spec.id)) return;  // "it" with nothing before: no object
    scene_.objects.push_back(spec);
  }

  void addConstraints(const Operation& op) {
    for (const auto& r : op.references) add(r);
    for (const auto& c : op.constraints) {
      if (!find(c.a) || (!c.b.empty() && !find(c.b))) continue;
      if (std::find(scene_.constraints.begin(), scene_.constraints.end(), c) ==
          scene_.constraints.end())
        scene_.constraints.push_back(c);
    }
  }

  // A move's support replaces the stated one; its other relations replace the stated ones.
  void forgetPlacement(const std::string& id, const Operation& op) {
    const bool new_support =
        std::any_of(op.constraints.begin(), op.constraints.end(),
                    [&](const Constraint& c) { return c.a == id && isSupport(c.relation); });
    auto& cs = scene_.constraints;
    cs.erase(std::remove_if(cs.begin(), cs.end(),
                            [&](const Constraint& c) {
                              return c.a == id && isSupport(c.relation) == new_support;
                            }),
             cs.end());
  }

  void replace(const ObjectSpec& target, const Operation& op) {
    if (!op.replacement) return;
    ObjectSpec* o = find(target.id);
    if (!o) {
      add(*op.replacement);
      return;
    }
    const std::string id = o->id;
    const int sentence = o->sentence;
    *o = *op.replacement;
    o->id = id;
    o->sentence = sentence;
  }

  void remove(const std::string& id) {
    auto& objects = scene_.objects;
    objects.erase(std::remove_if(objects.begin(), objects.end(),
                                 [&](const ObjectSpec& o) { return o.id == id; }),
                  objects.end());
    auto& cs = scene_.constraints;
    cs.erase(std::remove_if(cs.begin(), cs.end(),
                            [&](const Constraint& c) { return c.a == id || c.b == id; }),
             cs.end());
  }

  void note(const std::string& text) { parsed_.notes.push_back(text); }

  ParsedText& parsed_;
  SceneTemplate& scene_;
};

}  // namespace

ParsedText foldOperations(ParsedText parsed) {
  Folder folder(parsed);
  for (const Operation& op : parsed.operations) folder.fold(op);
  folder.finish();
  parsed.operations.clear();
  return parsed;
}

}  // namespace generate
