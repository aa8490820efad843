// Procedural models: a tiny solid builder (boxes, cylinders, frustum tubes) and the models
// made with it.
//
// Every primitive is emitted as its own closed, outward-facing, flat-shaded surface (each face
// has its own vertices carrying the face normal), so a model is a union of closed parts. Parts
// are authored in metres with +Z up and the front towards -Y; a final step moves the bounding
// box's bottom centre to the origin, so the canonical-frame contract holds by construction.
// Material names carry a material word ("wood_frame", "fabric_pillow") for the material
// analysis; colours are plain base colours.
#include "kbuild/procedural_models.h"

#include <cmath>
#include <numbers>

namespace kbuild {

namespace {

using Rgb = std::array<float, 3>;

class SolidBuilder {
 public:
  /// Index of a new material.
  uint32_t material(const std::string& name, Rgb colour) {
    kb::Material m;
    m.name = name;
    m.base_colour = colour;
    mesh_.materials.push_back(std::move(m));
    return static_cast<uint32_t>(mesh_.materials.size() - 1);
  }

  /// An axis-aligned box from `lo` to `hi`.
  void box(kb::Vec3 lo, kb::Vec3 hi, uint32_t mat) {
    const kb::Vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                           {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                           {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    quad(p[0], p[3], p[2], p[1], mat);  // bottom
    quad(p[4], p[5], p[6], p[7], mat);  // top
    quad(p[0], p[1], p[5], p[4], mat);  // front (-Y)
    quad(p[2], p[3], p[7], p[6], mat);  // back (+Y)
    quad(p[3], p[0], p[4], p[7], mat);  // left (-X)
    quad(p[1], p[2], p[6], p[5], mat);  // right (+X)
  }

  /// A box given by its centre and full size.
  void boxAt(kb::Vec3 centre, kb::Vec3 size, uint32_t mat) {
    kb::Vec3 half = size * 0.5;
    box(centre - half, centre + half, mat);
  }

  /// A vertical solid frustum (a cylinder when r0 == r1) around (x, y), from z0 to z1.
  void cylinder(double x, double y, double z0, double z1, double r0, double r1, int segments,
                uint32_t mat) {
    for (int i = 0; i < segments; ++i) {
      auto [c0, s0] = angle(i, segments);
      auto [c1, s1] = angle(i + 1, segments);
      kb::Vec3 b0{x + r0 * c0, y + r0 * s0, z0}, b1{x + r0 * c1, y + r0 * s1, z0};
      kb::Vec3 t0{x + r1 * c0, y + r1 * s0, z1}, t1{x + r1 * c1, y + r1 * s1, z1};
      quad(b0, b1, t1, t0, mat);
      triangle({x, y, z1}, t0, t1, mat);
      triangle({x, y, z0}, b1, b0, mat);
    }
  }

  /// A vertical frustum tube (a ring with walls `thickness` thick), open at neither end: the
  /// outer wall, the inner wall, and the rims at z0 and z1 close it.
  void tube(double x, double y, double z0, double z1, double r0, double r1, double thickness,
            int segments, uint32_t mat) {
    double i0 = r0 - thickness, i1 = r1 - thickness;
    for (int i = 0; i < segments; ++i) {
      auto [c0, s0] = angle(i, segments);
      auto [c1, s1] = angle(i + 1, segments);
      auto at = [&](double r, double c, double s, double z) {
        return kb::Vec3{x + r * c, y + r * s, z};
      };
      kb::Vec3 ob0 = at(r0, c0, s0, z0), ob1 = at(r0, c1, s1, z0);
      kb::Vec3 ot0 = at(r1, c0, s0, z1), ot1 = at(r1, c1, s1, z1);
      kb::Vec3 ib0 = at(i0, c0, s0, z0), ib1 = at(i0, c1, s1, z0);
      kb::Vec3 it0 = at(i1, c0, s0, z1), it1 = at(i1, c1, s1, z1);
      quad(ob0, ob1, ot1, ot0, mat);  // outer wall, facing out
      quad(ib1, ib0, it0, it1, mat);  // inner wall, facing the axis
      quad(ot0, ot1, it1, it0, mat);  // top rim
      quad(ob1, ob0, ib0, ib1, mat);  // bottom rim
    }
  }

  /// The mesh with its bounding box's bottom centre moved to the origin.
  kb::Mesh finish() {
    kb::Box3 bounds = mesh_.bounds();
    kb::Vec3 shift{-(bounds.min.x + bounds.max.x) * 0.5, -(bounds.min.y + bounds.max.y) * 0.5,
                   -bounds.min.z};
    for (size_t i = 0; i < mesh_.vertexCount(); ++i) {
      mesh_.positions[3 * i] += static_cast<float>(shift.x);
      mesh_.positions[3 * i + 1] += static_cast<float>(shift.y);
      mesh_.positions[3 * i + 2] += static_cast<float>(shift.z);
    }
    return std::move(mesh_);
  }

 private:
  static std::pair<double, double> angle(int i, int segments) {
    double a = 2.0 * std::numbers::pi * i / segments;
    return {std::cos(a), std::sin(a)};
  }

  // A planar quad a-b-c-d, counter-clockwise seen from outside.
  void quad(kb::Vec3 a, kb::Vec3 b, kb::Vec3 c, kb::Vec3 d, uint32_t mat) {
    kb::Vec3 n = cross(b - a, c - a);
    if (length(n) < 1e-12) n = cross(c - a, d - a);
    face({a, b, c, d}, n, mat);
  }

  void triangle(kb::Vec3 a, kb::Vec3 b, kb::Vec3 c, uint32_t mat) {
    face({a, b, c}, cross(b - a, c - a), mat);
  }

  // One flat face as a fan of triangles over its own vertices; degenerate triangles (a
  // frustum that ends in a point) are left out.
  void face(const std::vector<kb::Vec3>& corners, kb::Vec3 normal, uint32_t mat) {
    double len = length(normal);
    if (len < 1e-12) return;
    normal = normal * (1.0 / len);
    uint32_t first = static_cast<uint32_t>(mesh_.vertexCount());
    for (const kb::Vec3& p : corners) {
      mesh_.positions.insert(
          mesh_.positions.end(),
          {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
      mesh_.normals.insert(mesh_.normals.end(),
                           {static_cast<float>(normal.x), static_cast<float>(normal.y),
                            static_cast<float>(normal.z)});
    }
    for (uint32_t k = 1; k + 1 < corners.size(); ++k) {
      if (length(cross(corners[k] - corners[0], corners[k + 1] - corners[0])) < 1e-12) continue;
      mesh_.indices.insert(mesh_.indices.end(), {first, first + k, first + k + 1});
      mesh_.triangle_material.push_back(mat);
    }
  }

  kb::Mesh mesh_;
};

// Colours (sRGB-like, as MTL files give them).
constexpr Rgb kBlack{0.05f, 0.05f, 0.06f};
constexpr Rgb kDarkGrey{0.18f, 0.18f, 0.2f};
constexpr Rgb kGrey{0.5f, 0.5f, 0.52f};
constexpr Rgb kLightGrey{0.78f, 0.78f, 0.8f};
constexpr Rgb kWhite{0.93f, 0.93f, 0.91f};
constexpr Rgb kCream{0.95f, 0.9f, 0.76f};
constexpr Rgb kScreen{0.04f, 0.07f, 0.12f};
constexpr Rgb kDarkWood{0.3f, 0.18f, 0.09f};
constexpr Rgb kWood{0.62f, 0.43f, 0.25f};
constexpr Rgb kGold{0.78f, 0.62f, 0.26f};
constexpr Rgb kMirror{0.82f, 0.86f, 0.88f};
constexpr Rgb kRed{0.72f, 0.1f, 0.09f};
constexpr Rgb kBlue{0.12f, 0.27f, 0.66f};
constexpr Rgb kGreen{0.13f, 0.45f, 0.2f};
constexpr Rgb kBrown{0.45f, 0.27f, 0.13f};
constexpr Rgb kYellow{0.93f, 0.78f, 0.16f};

ProceduralModel finishModel(const std::string& slug, const std::string& name,
                            const std::string& catalog_category, std::vector<std::string> tags,
                            const std::string& category, SolidBuilder& builder,
                            double elevation_m = 0) {
  ProceduralModel model;
  model.mesh = builder.finish();
  model.category = category;
  CatalogEntry& e = model.entry;
  e.id = "proc:" + slug;
  e.name = name;
  e.category = catalog_category;
  e.tags = std::move(tags);
  e.creator = "sceneseer project";
  e.license = "CC0-1.0";
  e.source = kb::ModelSource::Procedural;
  kb::Vec3 size = model.mesh.bounds().size();
  e.width_m = size.x;
  e.depth_m = size.y;
  e.height_m = size.z;
  e.elevation_m = elevation_m;
  e.up_axis = "z";
  e.front_axis = "-y";
  return model;
}

ProceduralModel monitor() {
  SolidBuilder b;
  uint32_t body = b.material("plastic_monitor", kDarkGrey);
  uint32_t screen = b.material("glass_screen", kScreen);
  b.boxAt({0, 0.02, 0.0075}, {0.24, 0.18, 0.015}, body);        // foot
  b.boxAt({0, 0.05, 0.12}, {0.06, 0.025, 0.21}, body);          // neck
  b.box({-0.28, 0.0, 0.11}, {0.28, 0.035, 0.45}, body);         // panel
  b.box({-0.265, -0.002, 0.125}, {0.265, 0.0, 0.435}, screen);  // display, on the front
  return finishModel("monitor", "Computer monitor", "Office",
                     {"Electronics", "Computer", "Screen", "Display"}, "monitor", b);
}

ProceduralModel computerMouse() {
  SolidBuilder b;
  uint32_t body = b.material("plastic_mouse", kLightGrey);
  uint32_t buttons = b.material("plastic_buttons", kDarkGrey);
  b.boxAt({0, 0, 0.011}, {0.062, 0.11, 0.022}, body);
  b.boxAt({0, 0.01, 0.027}, {0.054, 0.085, 0.01}, body);
  b.boxAt({0, -0.016, 0.0335}, {0.05, 0.03, 0.003}, buttons);
  return finishModel("computer-mouse", "Computer mouse", "Office",
                     {"Electronics", "Computer", "Mouse"}, "computer mouse", b);
}

ProceduralModel keyboard() {
  SolidBuilder b;
  uint32_t base = b.material("plastic_keyboard", kDarkGrey);
  uint32_t keys = b.material("plastic_keys", kBlack);
  b.boxAt({0, 0, 0.008}, {0.44, 0.14, 0.016}, base);
  for (int row = 0; row < 5; ++row) {
    double y = -0.05 + row * 0.024;
    double width = row == 0 ? 0.3 : 0.41;  // the front row holds the space bar
    b.boxAt({0, y, 0.0205}, {width, 0.019, 0.009}, keys);
  }
  return finishModel("keyboard", "Computer keyboard", "Office",
                     {"Electronics", "Computer", "Keyboard"}, "keyboard", b);
}

ProceduralModel computerTower() {
  SolidBuilder b;
  uint32_t body = b.material("metal_case", kBlack);
  uint32_t panel = b.material("plastic_front", kDarkGrey);
  uint32_t light = b.material("plastic_power_button", {0.2f, 0.5f, 0.95f});
  b.boxAt({0, 0, 0.225}, {0.2, 0.45, 0.45}, body);
  b.box({-0.085, -0.227, 0.03}, {0.085, -0.225, 0.43}, panel);
  b.box({-0.015, -0.229, 0.38}, {0.015, -0.227, 0.41}, light);
  return finishModel("computer-tower", "Computer tower", "Office",
                     {"Electronics", "Computer", "Desktop", "PC"}, "computer tower", b);
}

// A built-in dishwasher: a white cabinet with a door, a control strip and a bar handle.
ProceduralModel dishwasher() {
  SolidBuilder b;
  uint32_t body = b.material("metal_dishwasher", kWhite);
  uint32_t strip = b.material("plastic_controls", kDarkGrey);
  uint32_t handle = b.material("metal_handle_steel", kLightGrey);
  b.box({-0.3, -0.29, 0.0}, {0.3, 0.3, 0.85}, body);
  b.box({-0.29, -0.3, 0.74}, {0.29, -0.29, 0.83}, strip);
  b.box({-0.2, -0.315, 0.69}, {0.2, -0.3, 0.71}, handle);
  return finishModel("dishwasher", "Dishwasher", "Kitchen", {"Appliance", "Dishes"}, "dishwasher", b);
}

// A mouse pad: a thin dark rectangle.
ProceduralModel mousePad() {
  SolidBuilder b;
  uint32_t pad = b.material("fabric_pad", kDarkGrey);
  b.box({-0.11, -0.09, 0.0}, {0.11, 0.09, 0.004}, pad);
  return finishModel("mouse-pad", "Mouse pad", "Office", {"Computer", "Mouse"}, "mouse pad", b);
}

// A book standing upright, its spine facing the viewer (-Y).
ProceduralModel book(const std::string& colour_name, Rgb colour, double height, double thickness) {
  SolidBuilder b;
  uint32_t cover = b.material("paper_cover_" + colour_name, colour);
  uint32_t pages = b.material("paper_pages", kCream);
  const double depth = height * 0.7, board = 0.003;
  b.box({-thickness / 2, -depth / 2, 0}, {-thickness / 2 + board, depth / 2, height}, cover);
  b.box({thickness / 2 - board, -depth / 2, 0}, {thickness / 2, depth / 2, height}, cover);
  b.box({-thickness / 2, -depth / 2, 0}, {thickness / 2, -depth / 2 + board, height}, cover);
  b.box({-thickness / 2 + board, -depth / 2 + board, 0.004},
        {thickness / 2 - board, depth / 2 - 0.003, height - 0.004}, pages);
  return finishModel("book-" + colour_name, "Book (" + colour_name + ")", "Living room",
                     {"Book", "Decoration"}, "book", b);
}

// A rectangle with a moulded border, hung flat on a wall; `inside` paints the picture.
template <typename Inside>
ProceduralModel framedPicture(const std::string& slug, const std::string& name,
                              const std::string& category, double width, double height,
                              double border, uint32_t frame, SolidBuilder& b, Inside inside,
                              double elevation_m) {
  const double depth = 0.03;
  b.box({-width / 2, 0, 0}, {width / 2, depth, border}, frame);                          // bottom
  b.box({-width / 2, 0, height - border}, {width / 2, depth, height}, frame);            // top
  b.box({-width / 2, 0, border}, {-width / 2 + border, depth, height - border}, frame);  // left
  b.box({width / 2 - border, 0, border}, {width / 2, depth, height - border}, frame);    // right
  inside(-width / 2 + border, width / 2 - border, border, height - border);
  return finishModel(slug, name, "Living room", {"Decoration", "Wall"}, category, b, elevation_m);
}

ProceduralModel paintingLandscape() {
  SolidBuilder b;
  uint32_t frame = b.material("wood_frame", kDarkWood);
  uint32_t sky = b.material("canvas_sky", {0.45f, 0.66f, 0.86f});
  uint32_t field = b.material("canvas_field", {0.3f, 0.55f, 0.22f});
  uint32_t sun = b.material("canvas_sun", kYellow);
  return framedPicture(
      "painting-landscape", "Landscape painting", "painting", 0.9, 0.65, 0.05, frame, b,
      [&](double x0, double x1, double z0, double z1) {
        double horizon = z0 + (z1 - z0) * 0.4;
        b.box({x0, 0.008, z0}, {x1, 0.022, horizon}, field);
        b.box({x0, 0.008, horizon}, {x1, 0.022, z1}, sky);
        b.box({x1 - 0.2, 0.006, z1 - 0.17}, {x1 - 0.1, 0.008, z1 - 0.07}, sun);
      },
      1.3);
}

ProceduralModel paintingAbstract() {
  SolidBuilder b;
  uint32_t frame = b.material("wood_frame", kBlack);
  uint32_t white = b.material("canvas_white", kWhite);
  uint32_t red = b.material("canvas_red", kRed);
  uint32_t blue = b.material("canvas_blue", kBlue);
  uint32_t yellow = b.material("canvas_yellow", kYellow);
  return framedPicture(
      "painting-abstract", "Abstract painting", "painting", 0.6, 0.8, 0.03, frame, b,
      [&](double x0, double x1, double z0, double z1) {
        double xm = x0 + (x1 - x0) * 0.55, zm = z0 + (z1 - z0) * 0.4;
        b.box({x0, 0.008, z0}, {x1, 0.022, z1}, white);
        b.box({x0, 0.006, zm}, {xm, 0.008, z1}, red);
        b.box({xm + 0.02, 0.006, z0}, {x1, 0.008, zm - 0.02}, blue);
        b.box({x0, 0.006, z0}, {x0 + 0.12, 0.008, z0 + 0.12}, yellow);
      },
      1.3);
}

ProceduralModel pictureFrame() {
  SolidBuilder b;
  uint32_t frame = b.material("wood_frame_gold", kGold);
  uint32_t mat = b.material("paper_mount", kWhite);
  uint32_t photo = b.material("paper_photo", {0.55f, 0.45f, 0.38f});
  return framedPicture(
      "picture-frame", "Picture frame", "painting", 0.4, 0.5, 0.035, frame, b,  // hangs: wall art
      [&](double x0, double x1, double z0, double z1) {
        b.box({x0, 0.01, z0}, {x1, 0.02, z1}, mat);
        b.box({x0 + 0.05, 0.008, z0 + 0.06}, {x1 - 0.05, 0.01, z1 - 0.06}, photo);
      },
      1.4);
}

ProceduralModel mirror() {
  SolidBuilder b;
  uint32_t frame = b.material("wood_frame", kDarkWood);
  uint32_t glass = b.material("glass_mirror", kMirror);
  return framedPicture(
      "mirror", "Wall mirror", "mirror", 0.5, 0.8, 0.04, frame, b,
      [&](double x0, double x1, double z0, double z1) {
        b.box({x0, 0.01, z0}, {x1, 0.02, z1}, glass);
      },
      1.1);
}

// A pillow lying flat, puffed up in the middle.
ProceduralModel pillow(const std::string& colour_name, Rgb colour) {
  SolidBuilder b;
  uint32_t fabric = b.material("fabric_pillow_" + colour_name, colour);
  b.boxAt({0, 0, 0.04}, {0.6, 0.4, 0.08}, fabric);
  b.boxAt({0, 0, 0.1}, {0.52, 0.32, 0.04}, fabric);
  b.boxAt({0, 0, 0.125}, {0.4, 0.22, 0.01}, fabric);
  return finishModel("pillow-" + colour_name, "Pillow (" + colour_name + ")", "Bedroom",
                     {"Cushion", "Bed", "Decoration"}, "pillow", b);
}

ProceduralModel sandwich() {
  SolidBuilder b;
  uint32_t bread = b.material("bread", {0.86f, 0.7f, 0.45f});
  uint32_t crust = b.material("bread_crust", {0.62f, 0.4f, 0.18f});
  uint32_t lettuce = b.material("lettuce", {0.35f, 0.7f, 0.2f});
  uint32_t cheese = b.material("cheese", {0.98f, 0.8f, 0.25f});
  uint32_t ham = b.material("ham", {0.9f, 0.55f, 0.55f});
  const double w = 0.11, d = 0.1;
  b.boxAt({0, 0, 0.006}, {w, d, 0.012}, crust);
  b.boxAt({0, 0, 0.016}, {w - 0.004, d - 0.004, 0.008}, bread);
  b.boxAt({0, 0, 0.0225}, {w + 0.006, d + 0.006, 0.005}, lettuce);
  b.boxAt({0, 0, 0.028}, {w - 0.006, d - 0.006, 0.006}, ham);
  b.boxAt({0, 0, 0.033}, {w - 0.002, d - 0.002, 0.004}, cheese);
  b.boxAt({0, 0, 0.039}, {w - 0.004, d - 0.004, 0.008}, bread);
  b.boxAt({0, 0, 0.048}, {w, d, 0.01}, crust);
  return finishModel("sandwich", "Sandwich", "Kitchen", {"Food"}, "sandwich", b);
}

// A small serving bowl: a foot and a flaring wall, hollow inside.
ProceduralModel bowl(const std::string& colour_name, Rgb colour) {
  SolidBuilder b;
  uint32_t glaze = b.material("ceramic_bowl_" + colour_name, colour);
  b.cylinder(0, 0, 0, 0.012, 0.045, 0.05, 32, glaze);
  b.tube(0, 0, 0.012, 0.075, 0.06, 0.085, 0.006, 32, glaze);
  b.cylinder(0, 0, 0.012, 0.018, 0.057, 0.062, 32, glaze);  // the inner bottom
  return finishModel("bowl-" + colour_name, "Bowl (" + colour_name + ")", "Kitchen",
                     {"Kitchen", "Tableware"}, "bowl", b);
}

ProceduralModel floorLamp() {
  SolidBuilder b;
  uint32_t metal = b.material("metal_lamp", kDarkGrey);
  uint32_t shade = b.material("fabric_shade", kCream);
  b.cylinder(0, 0, 0, 0.025, 0.16, 0.15, 32, metal);
  b.cylinder(0, 0, 0.025, 1.38, 0.013, 0.013, 16, metal);
  b.tube(0, 0, 1.32, 1.62, 0.23, 0.17, 0.008, 48, shade);
  b.cylinder(0, 0, 1.38, 1.42, 0.03, 0.03, 16, metal);  // bulb holder
  return finishModel("floor-lamp", "Floor lamp", "Lights", {"Lamp", "Light"}, "floor lamp", b);
}

ProceduralModel tableLamp(const std::string& colour_name, Rgb colour) {
  SolidBuilder b;
  uint32_t body = b.material("ceramic_lamp_" + colour_name, colour);
  uint32_t shade = b.material("fabric_shade_" + colour_name, colour);
  uint32_t metal = b.material("metal_fitting", kGrey);
  b.cylinder(0, 0, 0, 0.03, 0.08, 0.075, 32, body);
  b.cylinder(0, 0, 0.03, 0.26, 0.05, 0.035, 32, body);
  b.cylinder(0, 0, 0.26, 0.3, 0.01, 0.01, 12, metal);
  b.tube(0, 0, 0.27, 0.46, 0.15, 0.11, 0.005, 48, shade);
  return finishModel("table-lamp-" + colour_name, "Table lamp (" + colour_name + ")", "Lights",
                     {"Lamp", "Light"}, "table lamp", b);
}

// A plain dining chair: four legs, a seat and a back on the +Y side (its front faces -Y).
ProceduralModel chair(const std::string& colour_name, Rgb colour) {
  SolidBuilder b;
  uint32_t wood = b.material("wood_painted_" + colour_name, colour);
  const double w = 0.44, d = 0.46, seat = 0.45, leg = 0.035;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      double x = sx * (w / 2 - leg / 2), y = sy * (d / 2 - leg / 2);
      double top = sy > 0 ? 0.9 : seat - 0.03;  // back legs carry the back
      b.box({x - leg / 2, y - leg / 2, 0}, {x + leg / 2, y + leg / 2, top}, wood);
    }
  }
  b.box({-w / 2, -d / 2, seat - 0.03}, {w / 2, d / 2, seat + 0.01}, wood);
  b.box({-w / 2 + leg, d / 2 - 0.025, 0.62}, {w / 2 - leg, d / 2, 0.88}, wood);
  return finishModel("chair-" + colour_name, "Chair (" + colour_name + ")", "Kitchen",
                     {"Chair", "Seat", "Dining"}, "dining chair", b);
}

// Four square legs under a top, inset by `inset` from its edges.
void legs(SolidBuilder& b, double w, double d, double top_z, double leg, double inset, uint32_t mat) {
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const double x = sx * (w / 2 - inset - leg / 2), y = sy * (d / 2 - inset - leg / 2);
      b.box({x - leg / 2, y - leg / 2, 0}, {x + leg / 2, y + leg / 2, top_z}, mat);
    }
  }
}

// A w x d top, h high, on four 4 cm legs, with a 2 cm shelf between the legs at shelf_z.
void tableWithShelf(SolidBuilder& b, double w, double d, double h, double shelf_z, uint32_t mat) {
  legs(b, w, d, h - 0.03, 0.04, 0.02, mat);
  b.box({-w / 2, -d / 2, h - 0.03}, {w / 2, d / 2, h}, mat);
  b.box({-w / 2 + 0.06, -d / 2 + 0.06, shelf_z}, {w / 2 - 0.06, d / 2 - 0.06, shelf_z + 0.02}, mat);
}

// A small square side table: a top on four legs and a shelf between them.
ProceduralModel sideTable() {
  SolidBuilder b;
  tableWithShelf(b, 0.5, 0.5, 0.55, 0.15, b.material("wood_side_table", kWood));
  return finishModel("side-table", "Side table", "Living room", {"Table", "Side", "End table"},
                     "side table", b);
}

// A long, low cabinet on short legs: two doors and two drawers on the front (-Y), a top to set
// things on.
ProceduralModel sideboard() {
  SolidBuilder b;
  uint32_t wood = b.material("wood_sideboard", kDarkWood);
  uint32_t front = b.material("wood_sideboard_doors", kWood);
  uint32_t metal = b.material("metal_handles", kGrey);
  const double w = 1.6, d = 0.45, h = 0.82, foot = 0.1;
  legs(b, w, d, foot, 0.05, 0.03, wood);
  b.box({-w / 2, -d / 2, foot}, {w / 2, d / 2, h}, wood);
  for (int k = 0; k < 4; ++k) {
    const double x0 = -w / 2 + 0.02 + k * (w - 0.04) / 4, x1 = x0 + (w - 0.04) / 4 - 0.01;
    b.box({x0, -d / 2 - 0.01, foot + 0.03}, {x1, -d / 2, h - 0.03}, front);
    const double hx = k < 2 ? x1 - 0.05 : x0 + 0.04;
    b.box({hx, -d / 2 - 0.03, h - 0.25}, {hx + 0.015, -d / 2 - 0.01, h - 0.12}, metal);
  }
  return finishModel("sideboard", "Sideboard", "Dining room", {"Cabinet", "Buffet", "Storage"},
                     "sideboard", b);
}

// A slim hall table: a narrow top on four tall legs with a low shelf.
ProceduralModel consoleTable() {
  SolidBuilder b;
  tableWithShelf(b, 1.2, 0.35, 0.78, 0.18, b.material("wood_console", kWood));
  return finishModel("console-table", "Console table", "Living room", {"Table", "Hall", "Console"},
                     "console table", b);
}

}  // namespace

std::vector<ProceduralModel> proceduralModels() {
  std::vector<ProceduralModel> models;
  models.push_back(monitor());
  models.push_back(computerMouse());
  models.push_back(keyboard());
  models.push_back(computerTower());
  models.push_back(dishwasher());
  models.push_back(mousePad());
  models.push_back(book("red", kRed, 0.24, 0.035));
  models.push_back(book("blue", kBlue, 0.22, 0.03));
  models.push_back(book("green", kGreen, 0.2, 0.025));
  models.push_back(book("brown", kBrown, 0.26, 0.045));
  models.push_back(paintingLandscape());
  models.push_back(paintingAbstract());
  models.push_back(pictureFrame());
  models.push_back(mirror());
  models.push_back(pillow("white", kWhite));
  models.push_back(pillow("blue", kBlue));
  models.push_back(sandwich());
  models.push_back(bowl("blue", kBlue));
  models.push_back(bowl("white", kWhite));
  models.push_back(floorLamp());
  models.push_back(tableLamp("red", kRed));
  models.push_back(chair("red", kRed));
  models.push_back(sideTable());
  models.push_back(sideboard());
  models.push_back(consoleTable());
  return models;
}

}  // namespace kbuild
