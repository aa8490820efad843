// Reader for Sweet Home 3D furniture catalogs: PluginFurnitureCatalog.properties, a Java
// .properties file (ISO-8859-1) whose keys are "name#N", "width#N", ... for entry N.
//
// Two layers: parseJavaProperties() does the file syntax (comments, separators, continuation
// lines, escapes, Latin-1 to UTF-8) and keeps each property's line; parseCatalogProperties()
// groups the numbered keys into CatalogEntry values and checks them. Problems are appended to
// an ImportIssues list rather than stopping the read, so one bad line costs one entry at most.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"
#include "kbuild/catalog_entry.h"
#include "kbuild/import_issue.h"

namespace kbuild {

/// One key/value pair of a .properties file, both unescaped and in UTF-8.
struct Property {
  std::string key;
  std::string value;
  int line = 0;  ///< 1-based line where the property starts.
};

/// The properties of `bytes` in file order (a repeated key appears twice; the later wins in
/// Java). Syntax as java.util.Properties.load(InputStream): '#'/'!' comment lines, "key=value",
/// "key:value" or "key value", a trailing odd backslash continues the line, escapes \t \n \r \f
/// \uXXXX and \<any>. Input bytes are ISO-8859-1. A line that has a key but no separator or a
/// malformed \u escape is left out with an issue naming `file` and the line.
std::vector<Property> parseJavaProperties(std::string_view bytes, const std::string& file,
                                          ImportIssues& issues);

/// The furniture entries of a catalog .properties file, in increasing N.
///
/// Per entry N: name, category, tags (comma separated), width/depth/height (cm, converted to
/// metres), elevation and dropOnTopElevation (cm -> m), modelRotation (9 numbers, row-major),
/// doorOrWindow, movable, creator, license (falls back to the catalog-level "license"), id
/// (falls back to "<catalog id>#N") and model. source = Sh3fCatalog, source_path = `file`,
/// line = line of the entry's first key. Unknown keys are ignored.
///
/// Issues (with file and line): malformed lines, numbers that do not parse or sizes that are
/// not > 0, booleans other than true/false, a modelRotation that is not 9 numbers forming an
/// invertible matrix. An entry without a valid name, model, width, depth or height, or with a
/// bad modelRotation, is left out with a skipped issue.
/// Error when the file holds no numbered entry at all (it is not a furniture catalog).
kb::Result<std::vector<CatalogEntry>> parseCatalogProperties(std::string_view bytes,
                                                             const std::string& file,
                                                             ImportIssues& issues);

}  // namespace kbuild
