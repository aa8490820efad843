// Catalog fixtures: OBJ text generators and a libzip writer.
#include "kbuild/sh3f_fixture.h"

#include <gtest/gtest.h>
#include <zip.h>

#include <sstream>

namespace kbtest {

std::string boxesObj(const std::vector<std::vector<double>>& boxes, const std::string& material) {
  std::ostringstream obj;
  obj << "mtllib model.mtl\nusemtl " << material << "\n";
  int base = 1;
  for (const auto& b : boxes) {
    for (int i = 0; i < 8; ++i) {
      obj << "v " << b[(i & 1) ? 3 : 0] << " " << b[(i & 2) ? 4 : 1] << " " << b[(i & 4) ? 5 : 2] << "\n";
    }
    // Faces by corner bits (x = 1, y = 2, z = 4), outward winding.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
      obj << "f " << base + f[0] << " " << base + f[1] << " " << base + f[2] << " " << base + f[3] << "\n";
    }
    base += 8;
  }
  return obj.str();
}

std::string tableObj() {
  std::vector<std::vector<double>> boxes = {{0, 0.72, 0, 1, 0.75, 1}};
  for (double x : {0.0, 0.95}) {
    for (double z : {0.0, 0.95}) boxes.push_back({x, 0, z, x + 0.05, 0.72, z + 0.05});
  }
  return boxesObj(boxes, "oak");
}

std::string tessellatedCubeObj(int n) {
  std::ostringstream obj;
  obj << "mtllib model.mtl\nusemtl oak\n";
  // Each face: a corner and two axes whose cross product points outwards.
  const int faces[6][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0, 0, 0, 1, 0, 1, 0},
                           {0, 1, 0, 0, 0, 1, 1, 0, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1},
                           {0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 1, 0, 1, 0, 0}};
  int base = 1;
  for (const auto& f : faces) {
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        const double a = static_cast<double>(i) / n, b = static_cast<double>(j) / n;
        obj << "v " << f[0] + a * f[3] + b * f[6] << " " << f[1] + a * f[4] + b * f[7] << " "
            << f[2] + a * f[5] + b * f[8] << "\n";
      }
    }
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int a = base + j * (n + 1) + i, b = a + 1, c = b + n + 1, d = c - 1;
        obj << "f " << a << " " << b << " " << c << "\nf " << a << " " << c << " " << d << "\n";
      }
    }
    base += (n + 1) * (n + 1);
  }
  return obj.str();
}

void writeZip(const std::string& path, const std::map<std::string, std::string>& members) {
  int error = 0;
  zip_t* archive = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  ASSERT_NE(archive, nullptr) << "cannot create " << path;
  for (const auto& [name, bytes] : members) {
    zip_source_t* source = zip_source_buffer(archive, bytes.data(), bytes.size(), 0);
    ASSERT_NE(source, nullptr);
    ASSERT_GE(zip_file_add(archive, name.c_str(), source, ZIP_FL_OVERWRITE), 0);
  }
  ASSERT_EQ(zip_close(archive), 0) << "cannot write " << path;
}

std::string propertiesEntry(int n, const std::string& id, const std::string& name,
                            const std::string& category, const std::string& model,
                            double width_cm, double depth_cm, double height_cm) {
  std::ostringstream p;
  p << "id#" << n << "=" << id << "\n"
    << "name#" << n << "=" << name << "\n"
    << "category#" << n << "=" << category << "\n"
    << "model#" << n << "=" << model << "\n"
    << "width#" << n << "=" << width_cm << "\n"
    << "depth#" << n << "=" << depth_cm << "\n"
    << "height#" << n << "=" << height_cm << "\n"
    << "creator#" << n << "=Test\n\n";
  return p.str();
}

}  // namespace kbtest
