// The compact form of a partial (partial_file.h), for ranks that pass partials in memory: the
// partial's JSON lines without its reservoirs, then the reservoirs' rows as raw little-endian
// numbers. Rows are most of a partial at scale (900,000 at 10x), and raw numbers cost no
// formatting or parsing; doubles keep their bits, so the merge is exactly that of the text form.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "kbuild/partial_file.h"

namespace kbuild {

namespace {

constexpr char kMagic[8] = {'S', 'S', 'K', 'B', 'P', 'B', '1', '\0'};

class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}
  template <typename T>
  void put(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  void order(const SampleOrder& o) {
    put(o.replica), put(o.file), put(o.scene), put(o.item);
  }

 private:
  std::string& out_;
};

// Reads what Writer wrote; throws on a read past the end (a truncated partial).
class Reader {
 public:
  Reader(const std::string& in, size_t at, uint64_t seed) : in_(in), at_(at), seed_(seed) {}
  template <typename T>
  T get() {
    if (in_.size() - at_ < sizeof(T)) throw std::out_of_range("the partial is truncated");
    T value;
    std::memcpy(&value, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <typename Row>
  void order(Row& row) {
    row.order = {get<uint32_t>(), get<uint32_t>(), get<uint32_t>(), get<uint32_t>()};
    row.priority = samplePriority(seed_, row.order);
  }
  bool done() const { return at_ == in_.size(); }

 private:
  const std::string& in_;
  size_t at_;
  uint64_t seed_;
};

void putRow(Writer& w, const RelPosRow& r) {
  w.order(r.order);
  w.put<int32_t>(r.scene_type), w.put(r.x_m), w.put(r.y_m), w.put(r.z_m), w.put(r.theta_rad);
}
void putRow(Writer& w, const SizeRow& r) {
  w.order(r.order);
  w.put<int32_t>(r.category), w.put(r.x_m), w.put(r.y_m), w.put(r.z_m);
}
void putRow(Writer& w, const ValueRow& r) {
  w.order(r.order);
  w.put(r.v[0]), w.put(r.v[1]), w.put(r.v[2]);
}

void putKey(Writer& w, int k) { w.put<int32_t>(k); }
void putKey(Writer& w, const PriorAccumulator::Key3& k) {
  w.put<int32_t>(std::get<0>(k)), w.put<int32_t>(std::get<1>(k)), w.put<int32_t>(std::get<2>(k));
}

template <typename Map>
void putReservoirs(Writer& w, const Map& map) {
  w.put<uint64_t>(map.size());
  for (const auto& [key, reservoir] : map) {
    putKey(w, key);
    w.put<int64_t>(reservoir.total());
    w.put<uint64_t>(reservoir.rows().size());
    // Rows in the reservoir's own order: restoring offers them again, and what a reservoir
    // keeps does not depend on the order of offers.
    for (const auto& row : reservoir.rows()) putRow(w, row);
  }
}

struct Ids {
  size_t count;
  int operator()(Reader& r) const {
    const int32_t i = r.get<int32_t>();
    if (i < 0 || static_cast<size_t>(i) >= count)
      throw std::out_of_range("string index " + std::to_string(i) + " out of range");
    return i;
  }
};

void getRow(Reader& r, const Ids& id, RelPosRow& row) {
  r.order(row);
  row.scene_type = id(r);
  row.x_m = r.get<double>(), row.y_m = r.get<double>(), row.z_m = r.get<double>();
  row.theta_rad = r.get<double>();
}
void getRow(Reader& r, const Ids& id, SizeRow& row) {
  r.order(row);
  row.category = id(r);
  row.x_m = r.get<double>(), row.y_m = r.get<double>(), row.z_m = r.get<double>();
}
void getRow(Reader& r, const Ids&, ValueRow& row) {
  r.order(row);
  for (double& v : row.v) v = r.get<double>();
}

void getKey(Reader& r, const Ids& id, int& k) { k = id(r); }
void getKey(Reader& r, const Ids& id, PriorAccumulator::Key3& k) {
  const int a = id(r), b = id(r), c = id(r);
  k = {a, b, c};
}

template <typename Map>
void getReservoirs(Reader& r, const Ids& id, size_t cap, Map& map) {
  const uint64_t keys = r.get<uint64_t>();
  for (uint64_t k = 0; k < keys; ++k) {
    typename Map::key_type key;
    getKey(r, id, key);
    const int64_t total = r.get<int64_t>();
    const uint64_t count = r.get<uint64_t>();
    using Row = typename std::decay_t<decltype(std::declval<typename Map::mapped_type>().rows())>::value_type;
    std::vector<Row> rows;
    for (uint64_t i = 0; i < count; ++i) getRow(r, id, rows.emplace_back());
    map[key].restore(std::move(rows), total, cap);
  }
}

}  // namespace

std::string encodePartialCompact(const PartialHeader& header, const MiningRun& run) {
  std::string lines;
  (void)encodePartialLines(
      header, run,
      [&lines](const std::string& line) {
        lines += line + "\n";
        return kb::ok();
      },
      /*with_reservoirs=*/false);
  std::string out(kMagic, sizeof kMagic);
  Writer w(out);
  w.put<uint64_t>(lines.size());
  out += lines;
  const PriorAccumulator::State& s = run.priors.state();
  putReservoirs(w, s.relpos);
  putReservoirs(w, s.sizes);
  putReservoirs(w, s.gaps);
  putReservoirs(w, s.rooms);
  return out;
}

kb::Result<PartialRun> decodePartialCompact(const std::string& bytes, const std::string& name) {
  const size_t head = sizeof kMagic + sizeof(uint64_t);
  if (bytes.size() < head || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return kb::fail(name + ": not a compact kbuild partial (no SSKBPB1 mark at its start)");
  uint64_t text_size = 0;
  std::memcpy(&text_size, bytes.data() + sizeof kMagic, sizeof text_size);
  if (bytes.size() - head < text_size)
    return kb::fail(name + ": the compact partial is truncated (its text part is cut short)");
  auto part = decodePartial(bytes.substr(head, text_size), name);
  if (!part) return part.error();
  PriorAccumulator::State& s = part->run.priors.mutableState();
  const MiningOptions& mining = part->header.mining;
  Reader r(bytes, head + text_size, mining.seed);
  const Ids id{s.strings.size()};
  try {
    getReservoirs(r, id, mining.relpos_cap, s.relpos);
    getReservoirs(r, id, mining.stats_cap, s.sizes);
    getReservoirs(r, id, mining.stats_cap, s.gaps);
    getReservoirs(r, id, mining.stats_cap, s.rooms);
  } catch (const std::exception& e) {
    return kb::fail(name + ": in the compact partial's samples: " + e.what());
  }
  if (!r.done()) return kb::fail(name + ": bytes after the compact partial's samples");
  return part;
}

}  // namespace kbuild
