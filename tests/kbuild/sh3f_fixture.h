// Builds small Sweet Home 3D catalogs (.sh3f zip archives) for import tests: a properties
// file plus OBJ/MTL members, with the option to break any part.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace kbtest {

/// OBJ text for axis-aligned boxes in the OBJ's own +Y-up frame, each box given as
/// {min_x, min_y, min_z, max_x, max_y, max_z}; all faces use material `material`.
std::string boxesObj(const std::vector<std::vector<double>>& boxes, const std::string& material);

/// A table: a top slab over four legs, 1 x 1 x 0.75 units (Y up).
std::string tableObj();

/// A unit cube (OBJ units, Y up) whose faces are n x n grids of quads split into two
/// triangles each (12 n^2 triangles, outward), every face with its own vertices, material oak.
std::string tessellatedCubeObj(int n);

/// Writes a zip archive with the given members (name -> bytes). Aborts the test on failure.
void writeZip(const std::string& path, const std::map<std::string, std::string>& members);

/// One catalog entry's properties lines for index n.
std::string propertiesEntry(int n, const std::string& id, const std::string& name,
                            const std::string& category, const std::string& model,
                            double width_cm, double depth_cm, double height_cm);

}  // namespace kbtest
