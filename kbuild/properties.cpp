// Java .properties syntax and the Sweet Home 3D furniture keys on top of it.
//
// The syntax pass walks the bytes once, joining continuation lines into a logical line and
// recording the physical line it started on; unescaping converts ISO-8859-1 bytes and \uXXXX
// escapes to UTF-8 in the same step. The catalog pass buckets properties by their "#N" suffix
// in an ordered map, so entries come out in N order whatever the file order.
#include "kbuild/properties.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

namespace kbuild {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\f'; }
bool isLineEnd(char c) { return c == '\n' || c == '\r'; }

void appendUtf8(std::string& out, uint32_t code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

std::optional<uint32_t> parseHex4(std::string_view text, size_t at) {
  if (at + 4 > text.size()) return std::nullopt;
  uint32_t code = 0;
  for (size_t i = at; i < at + 4; ++i) {
    const char c = text[i];
    code <<= 4;
    if (c >= '0' && c <= '9')
      code |= static_cast<uint32_t>(c - '0');
    else if (c >= 'a' && c <= 'f')
      code |= static_cast<uint32_t>(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F')
      code |= static_cast<uint32_t>(c - 'A' + 10);
    else
      return std::nullopt;
  }
  return code;
}

/// Unescapes a Latin-1 key or value into UTF-8; nullopt on a malformed \u escape.
std::optional<std::string> unescape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c != '\\') {
      appendUtf8(out, c);  // ISO-8859-1 byte == code point.
      continue;
    }
    if (++i == text.size()) break;  // A lone trailing backslash is dropped, as in Java.
    const char e = text[i];
    switch (e) {
      case 't':
        out += '\t';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 'f':
        out += '\f';
        break;
      case 'u': {
        std::optional<uint32_t> code = parseHex4(text, i + 1);
        if (!code) return std::nullopt;
        i += 4;
        // A surrogate pair spelt as two escapes becomes one code point.
        if (*code >= 0xD800 && *code < 0xDC00 && i + 2 < text.size() && text[i + 1] == '\\' &&
            text[i + 2] == 'u') {
          std::optional<uint32_t> low = parseHex4(text, i + 3);
          if (low && *low >= 0xDC00 && *low < 0xE000) {
            *code = 0x10000 + ((*code - 0xD800) << 10) + (*low - 0xDC00);
            i += 6;
          }
        }
        if (*code >= 0xD800 && *code < 0xE000) *code = 0xFFFD;  // Unpaired surrogate.
        appendUtf8(out, *code);
        break;
      }
      default:
        appendUtf8(out, static_cast<unsigned char>(e));
        break;
    }
  }
  return out;
}

std::string_view trim(std::string_view text) {
  const auto blank = [](char c) {
    return c == ' ' || c == '\t' || c == '\f' || c == '\r' || c == '\n';
  };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

std::optional<double> parseNumber(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<bool> parseBool(std::string_view text) {
  text = trim(text);
  auto equalsNoCase = [&](std::string_view word) {
    if (text.size() != word.size()) return false;
    for (size_t i = 0; i < word.size(); ++i) {
      if (std::tolower(static_cast<unsigned char>(text[i])) != word[i]) return false;
    }
    return true;
  };
  if (equalsNoCase("true")) return true;
  if (equalsNoCase("false")) return false;
  return std::nullopt;
}

/// Splits "key#12" into ("key", 12); number -1 when there is no '#', -2 when the suffix is not
/// a non-negative integer.
std::pair<std::string_view, int> splitKey(std::string_view key) {
  const size_t hash = key.rfind('#');
  if (hash == std::string_view::npos) return {key, -1};
  const std::string_view digits = key.substr(hash + 1);
  int number = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
      number < 0) {
    return {key.substr(0, hash), -2};
  }
  return {key.substr(0, hash), number};
}

struct EntryDraft {
  CatalogEntry entry;
  bool has_name = false, has_model = false, has_width = false, has_depth = false,
       has_height = false, bad_rotation = false;
  int rotation_line = 0;
};

}  // namespace

std::vector<Property> parseJavaProperties(std::string_view bytes, const std::string& file,
                                          ImportIssues& issues) {
  std::vector<Property> properties;
  size_t i = 0;
  int line = 1;
  const size_t n = bytes.size();
  auto skipLineEnd = [&] {
    if (i < n && bytes[i] == '\r') ++i;
    if (i < n && bytes[i] == '\n') ++i;
    ++line;
  };
  std::string logical;
  while (i < n) {
    // Start of a natural line: blank lines and comments.
    while (i < n && isBlank(bytes[i])) ++i;
    if (i == n) break;
    if (isLineEnd(bytes[i])) {
      skipLineEnd();
      continue;
    }
    if (bytes[i] == '#' || bytes[i] == '!') {
      while (i < n && !isLineEnd(bytes[i])) ++i;
      if (i < n) skipLineEnd();
      continue;
    }

    // Join continuation lines into one logical line.
    const int start_line = line;
    logical.clear();
    while (true) {
      const size_t begin = i;
      while (i < n && !isLineEnd(bytes[i])) ++i;
      std::string_view piece = bytes.substr(begin, i - begin);
      size_t backslashes = 0;
      while (backslashes < piece.size() && piece[piece.size() - 1 - backslashes] == '\\') {
        ++backslashes;
      }
      const bool continues = backslashes % 2 == 1;
      if (continues) piece.remove_suffix(1);
      logical.append(piece);
      if (i < n) skipLineEnd();
      if (!continues || i == n) break;
      while (i < n && isBlank(bytes[i])) ++i;
    }

    // Key, separator, value.
    size_t k = 0;
    bool separator = false;
    while (k < logical.size()) {
      const char c = logical[k];
      if (c == '\\') {
        k += 2;
        continue;
      }
      if (c == '=' || c == ':' || isBlank(c)) break;
      ++k;
    }
    if (k > logical.size()) k = logical.size();
    const std::string_view raw_key(logical.data(), k);
    size_t v = k;
    while (v < logical.size() && isBlank(logical[v])) {
      ++v;
      separator = true;
    }
    if (v < logical.size() && (logical[v] == '=' || logical[v] == ':')) {
      ++v;
      separator = true;
      while (v < logical.size() && isBlank(logical[v])) ++v;
    }
    if (!separator) {
      issues.push_back({file, "", start_line,
                        "line '" + std::string(raw_key.substr(0, 60)) +
                            "' has no '=' or ':' between a key and a value; line ignored",
                        false});
      continue;
    }
    std::optional<std::string> key = unescape(raw_key);
    std::optional<std::string> value = unescape(std::string_view(logical).substr(v));
    if (!key || !value) {
      issues.push_back({file, "", start_line,
                        "malformed \\uXXXX escape (four hex digits expected); line ignored",
                        false});
      continue;
    }
    properties.push_back({std::move(*key), std::move(*value), start_line});
  }
  return properties;
}

kb::Result<std::vector<CatalogEntry>> parseCatalogProperties(std::string_view bytes,
                                                             const std::string& file,
                                                             ImportIssues& issues) {
  const std::vector<Property> properties = parseJavaProperties(bytes, file, issues);

  std::map<int, EntryDraft> drafts;
  std::string catalog_license, catalog_id;
  for (const Property& property : properties) {
    const auto [base, number] = splitKey(property.key);
    if (number == -1) {
      if (base == "license") catalog_license = std::string(trim(property.value));
      if (base == "id") catalog_id = std::string(trim(property.value));
      continue;
    }
    if (number == -2) {
      issues.push_back({file, "", property.line,
                        "key '" + property.key + "' has no entry number after '#'; ignored",
                        false});
      continue;
    }
    const auto [it, inserted] = drafts.try_emplace(number);
    EntryDraft& draft = it->second;
    CatalogEntry& entry = draft.entry;
    if (inserted) entry.line = property.line;
    const std::string_view value = property.value;
    const std::string label = property.key;

    const int entry_number = number;  // lambdas may not capture structured bindings (clang 14)
    auto issue = [&](const std::string& message) {
      issues.push_back({file, entry.id.empty() ? "#" + std::to_string(entry_number) : entry.id,
                        property.line, message, false});
    };
    auto length = [&](bool positive) -> std::optional<double> {
      std::optional<double> cm = parseNumber(value);
      if (!cm) {
        issue(label + ": '" + std::string(trim(value)) +
              "' is not a number (centimetres expected)");
        return std::nullopt;
      }
      if (positive && *cm <= 0) {
        issue(label + ": " + std::string(trim(value)) + " must be greater than 0 (centimetres)");
        return std::nullopt;
      }
      return *cm / 100.0;
    };
    auto flag = [&](bool& out) {
      std::optional<bool> parsed = parseBool(value);
      if (parsed)
        out = *parsed;
      else
        issue(label + ": '" + std::string(trim(value)) + "' is not true or false; default kept");
    };

    if (base == "name") {
      entry.name = std::string(trim(value));
      draft.has_name = !entry.name.empty();
    } else if (base == "id") {
      entry.id = std::string(trim(value));
    } else if (base == "category") {
      entry.category = std::string(trim(value));
    } else if (base == "tags") {
      entry.tags.clear();
      std::string_view rest = value;
      while (!rest.empty()) {
        const size_t comma = rest.find(',');
        const std::string_view tag = trim(rest.substr(0, comma));
        if (!tag.empty()) entry.tags.emplace_back(tag);
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
      }
    } else if (base == "model") {
      entry.model_entry = std::string(trim(value));
      draft.has_model = !entry.model_entry.empty();
    } else if (base == "width") {
      if (auto m = length(true)) entry.width_m = *m;
      draft.has_width = entry.width_m > 0;
    } else if (base == "depth") {
      if (auto m = length(true)) entry.depth_m = *m;
      draft.has_depth = entry.depth_m > 0;
    } else if (base == "height") {
      if (auto m = length(true)) entry.height_m = *m;
      draft.has_height = entry.height_m > 0;
    } else if (base == "elevation") {
      if (auto m = length(false)) entry.elevation_m = *m;
    } else if (base == "dropOnTopElevation") {
      if (auto m = length(false)) entry.drop_on_top_m = *m;
    } else if (base == "modelRotation") {
      std::array<double, 9> matrix{};
      size_t count = 0;
      bool numbers = true;
      std::string_view rest = trim(value);
      while (!rest.empty()) {
        size_t end = 0;
        while (end < rest.size() && !isBlank(rest[end]) && rest[end] != ',') ++end;
        std::optional<double> number_value = parseNumber(rest.substr(0, end));
        if (!number_value)
          numbers = false;
        else if (count < 9)
          matrix[count] = *number_value;
        ++count;
        rest = trim(rest.substr(end));
        if (!rest.empty() && rest.front() == ',') rest = trim(rest.substr(1));
      }
      const double det = matrix[0] * (matrix[4] * matrix[8] - matrix[5] * matrix[7]) -
                         matrix[1] * (matrix[3] * matrix[8] - matrix[5] * matrix[6]) +
                         matrix[2] * (matrix[3] * matrix[7] - matrix[4] * matrix[6]);
      draft.rotation_line = property.line;
      if (!numbers || count != 9) {
        draft.bad_rotation = true;
        issue(label + ": expected 9 numbers (a row-major 3x3 matrix), got '" +
              std::string(trim(value)) + "'");
      } else if (std::fabs(det) < 1e-6) {
        draft.bad_rotation = true;
        issue(label + ": the matrix is singular (determinant " + std::to_string(det) + ")");
      } else {
        draft.bad_rotation = false;
        entry.model_rotation = matrix;
      }
    } else if (base == "doorOrWindow") {
      flag(entry.door_or_window);
    } else if (base == "movable") {
      flag(entry.movable);
    } else if (base == "creator") {
      entry.creator = std::string(trim(value));
    } else if (base == "license") {
      entry.license = std::string(trim(value));
    }
  }

  if (drafts.empty()) {
    return kb::fail("'" + file +
                    "' holds no furniture entries (keys such as name#1, model#1); "
                    "is it a Sweet Home 3D furniture catalog?");
  }

  // Check each entry and fill the catalog-level fallbacks.
  const std::string id_prefix = catalog_id.empty() ? file : catalog_id;
  std::vector<CatalogEntry> entries;
  entries.reserve(drafts.size());
  for (auto& [number, draft] : drafts) {
    CatalogEntry& entry = draft.entry;
    if (entry.id.empty()) entry.id = id_prefix + "#" + std::to_string(number);
    std::string missing;
    const int entry_number = number;  // lambdas may not capture structured bindings (clang 14)
    auto need = [&](bool present, const char* key) {
      if (present) return;
      if (!missing.empty()) missing += ", ";
      missing += std::string(key) + "#" + std::to_string(entry_number);
    };
    need(draft.has_name, "name");
    need(draft.has_model, "model");
    need(draft.has_width, "width");
    need(draft.has_depth, "depth");
    need(draft.has_height, "height");
    if (!missing.empty()) {
      issues.push_back({file, entry.id, entry.line, "entry left out: no valid " + missing, true});
      continue;
    }
    if (draft.bad_rotation) {
      issues.push_back({file, entry.id, draft.rotation_line,
                        "entry left out: its modelRotation#" + std::to_string(number) +
                            " is unusable, so its orientation is unknown",
                        true});
      continue;
    }
    if (entry.license.empty()) entry.license = catalog_license;
    entry.source = kb::ModelSource::Sh3fCatalog;
    entry.source_path = file;
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace kbuild
