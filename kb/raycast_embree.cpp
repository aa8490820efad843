// The Embree wrapper: the only file of the project that includes Embree (raycast.h).
//
// One RTCDevice per process, created on first use (a function-local static, so creation is
// thread-safe) and released at exit; its error callback stores the message per thread so a
// failing build() can return it instead of printing. Every caster's triangles go through
// newTriangleScene().
// - RayCaster owns one RTCScene with a single triangle geometry. allHits() collects every
//   crossing in one traversal: the geometry's intersection filter appends the candidate hit to a
//   buffer carried in an extended intersect context and rejects it, so Embree keeps traversing.
//   firstHit() passes a context without a buffer and the same filter accepts everything.
// - SceneRayCaster: bottom-level scenes are cached by mesh address, with a weak pointer to
//   detect a mesh that died (and an address reused); the top-level scene holds shared
//   references to the bottom levels it instances. Normals of instance hits come back in the
//   mesh frame and are carried to the world with Rz * S^-1.
// - RayCrossingCounter counts in its filter and rejects every hit.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <string>

#include "kb/raycast.h"

namespace kb {

namespace {

// Error messages from Embree's callback: per thread (Embree reports on the calling thread),
// plus the last one globally in case an error surfaces on a worker thread.
thread_local std::string t_last_error;
std::mutex g_error_mutex;
std::string g_last_error;

void onEmbreeError(void* /*user*/, RTCError code, const char* message) {
  std::string text = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                     (message != nullptr ? message : "(no message)");
  t_last_error = text;
  std::lock_guard<std::mutex> lock(g_error_mutex);
  g_last_error = std::move(text);
}

struct SharedDevice {
  RTCDevice device = nullptr;
  std::string creation_error;

  SharedDevice() {
    device = rtcNewDevice("verbose=0");
    if (device == nullptr) {
      creation_error = "could not create the Embree device (error " +
                       std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")";
      return;
    }
    rtcSetDeviceErrorFunction(device, onEmbreeError, nullptr);
  }
  ~SharedDevice() {
    if (device != nullptr) rtcReleaseDevice(device);
  }
  SharedDevice(const SharedDevice&) = delete;
  SharedDevice& operator=(const SharedDevice&) = delete;
};

SharedDevice& sharedDevice() {
  static SharedDevice shared;
  return shared;
}

// The message for the error Embree just reported on this thread, or a generic one.
std::string takeEmbreeError(RTCDevice device, const char* what) {
  RTCError code = rtcGetDeviceError(device);
  std::string message = t_last_error;
  t_last_error.clear();
  if (message.empty()) {
    std::lock_guard<std::mutex> lock(g_error_mutex);
    message = g_last_error;
  }
  if (message.empty()) message = "Embree error " + std::to_string(static_cast<int>(code));
  return std::string(what) + ": " + message;
}

// The intersect context extended with the hit buffer; Embree passes our pointer back to the
// filter, so the first member must be the RTCIntersectContext.
struct CollectContext {
  RTCIntersectContext base;
  std::vector<RayHit>* hits = nullptr;
};

void collectFilter(const RTCFilterFunctionNArguments* args) {
  const auto* context = reinterpret_cast<const CollectContext*>(args->context);
  if (context == nullptr || context->hits == nullptr) return;  // firstHit(): accept
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    Vec3 n{RTCHitN_Ng_x(args->hit, args->N, i), RTCHitN_Ng_y(args->hit, args->N, i),
               RTCHitN_Ng_z(args->hit, args->N, i)};
    double len = length(n);
    if (len > 0) n = n * (1.0 / len);
    RayHit hit;
    hit.distance_m = RTCRayN_tfar(args->ray, args->N, i);  // Embree sets tfar to the hit t
    hit.normal = n;
    hit.normal_z = n.z;
    hit.triangle = RTCHitN_primID(args->hit, args->N, i);
    context->hits->push_back(hit);
    args->valid[i] = 0;  // reject, so the traversal continues
  }
}

bool finite(double v) { return std::isfinite(v); }

/// The shared device, or the reason it could not be made.
Result<RTCDevice> device() {
  SharedDevice& shared = sharedDevice();
  if (shared.device == nullptr) return fail(shared.creation_error);
  return shared.device;
}

/// How a triangle scene is built.
struct TriangleSceneOptions {
  bool robust = false;  ///< RTC_SCENE_FLAG_ROBUST: no ray slips through a shared edge.
  RTCFilterFunctionN filter = nullptr;  ///< The geometry's intersection filter, or none.
};

/// A committed scene of one triangle geometry over `xyz` (3 floats a vertex) and `indices`
/// (3 a triangle; null for 0, 1, 2...), copied; no geometry when there are no triangles.
/// The caller owns the scene. Errors: Embree's message.
Result<RTCScene> newTriangleScene(const float* xyz, size_t vertex_count, const uint32_t* indices,
                                  size_t triangle_count, TriangleSceneOptions options) {
  Result<RTCDevice> dev = device();
  if (!dev) return dev.error();
  RTCScene scene = rtcNewScene(*dev);
  if (scene == nullptr) return fail(takeEmbreeError(*dev, "creating a scene"));
  if (options.robust) rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
  if (triangle_count > 0) {
    RTCGeometry geometry = rtcNewGeometry(*dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (geometry == nullptr) {
      rtcReleaseScene(scene);
      return fail(takeEmbreeError(*dev, "creating a geometry"));
    }
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertex_count));
    auto* out = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), triangle_count));
    if (vertices == nullptr || out == nullptr) {
      rtcReleaseGeometry(geometry);
      rtcReleaseScene(scene);
      return fail(takeEmbreeError(*dev, "allocating geometry buffers"));
    }
    std::copy(xyz, xyz + 3 * vertex_count, vertices);
    for (size_t k = 0; k < 3 * triangle_count; ++k) {
      out[k] = indices != nullptr ? indices[k] : static_cast<uint32_t>(k);
    }
    if (options.filter != nullptr) rtcSetGeometryIntersectFilterFunction(geometry, options.filter);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(scene);
  if (rtcGetDeviceError(*dev) != RTC_ERROR_NONE) {
    rtcReleaseScene(scene);
    return fail(takeEmbreeError(*dev, "building the ray-casting scene"));
  }
  return scene;
}

}  // namespace

struct RayCaster::Impl {
  RTCScene scene = nullptr;
  size_t triangle_count = 0;
  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

RayCaster::RayCaster(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RayCaster::RayCaster(RayCaster&& other) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&& other) noexcept = default;
RayCaster::~RayCaster() = default;

size_t RayCaster::triangleCount() const { return impl_ ? impl_->triangle_count : 0; }

Result<RayCaster> RayCaster::build(const Mesh& mesh) {
  // Validate the input.
  if (mesh.positions.size() % 3 != 0) {
    return fail("mesh positions are not a multiple of 3 floats");
  }
  if (mesh.indices.size() % 3 != 0) return fail("mesh indices are not a multiple of 3");
  const size_t vertex_count = mesh.vertexCount();
  const size_t triangle_count = mesh.triangleCount();
  for (float p : mesh.positions) {
    if (!finite(p)) return fail("mesh has a non-finite vertex position");
  }
  for (uint32_t i : mesh.indices) {
    if (i >= vertex_count) {
      return fail("mesh index " + std::to_string(i) + " is out of range (" +
                      std::to_string(vertex_count) + " vertices)");
    }
  }

  Result<RTCScene> scene = newTriangleScene(mesh.positions.data(), vertex_count, mesh.indices.data(),
                                            triangle_count, {/*robust=*/true, collectFilter});
  if (!scene) return scene.error();
  auto impl = std::make_unique<Impl>();
  impl->triangle_count = triangle_count;
  impl->scene = *scene;
  return RayCaster(std::move(impl));
}

namespace {

// Fills an Embree ray; returns false when the query cannot hit anything.
bool makeRay(Vec3 origin, Vec3 dir, double max_dist_m, RTCRayHit& ray_hit) {
  double len = length(dir);
  if (!(len > 0) || !finite(len) || !(max_dist_m > 0)) return false;
  if (!finite(origin.x) || !finite(origin.y) || !finite(origin.z)) return false;
  dir = dir * (1.0 / len);
  RTCRay& ray = ray_hit.ray;
  ray.org_x = static_cast<float>(origin.x);
  ray.org_y = static_cast<float>(origin.y);
  ray.org_z = static_cast<float>(origin.z);
  ray.dir_x = static_cast<float>(dir.x);
  ray.dir_y = static_cast<float>(dir.y);
  ray.dir_z = static_cast<float>(dir.z);
  ray.tnear = 0.0f;
  ray.tfar = static_cast<float>(max_dist_m);
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray_hit.hit.primID = RTC_INVALID_GEOMETRY_ID;
  ray_hit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return true;
}

}  // namespace

void RayCaster::allHits(Vec3 origin, Vec3 dir, double max_dist_m,
                        std::vector<RayHit>& hits) const {
  hits.clear();
  if (!impl_ || impl_->triangle_count == 0) return;
  RTCRayHit ray_hit;
  if (!makeRay(origin, dir, max_dist_m, ray_hit)) return;
  CollectContext context;
  rtcInitIntersectContext(&context.base);
  context.hits = &hits;
  rtcIntersect1(impl_->scene, &context.base, &ray_hit);

  // Sort by distance; keep one hit per crossing of a surface: a ray through an edge or vertex
  // meets several triangles at one point with the same normal.
  std::sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) {
    return a.distance_m != b.distance_m ? a.distance_m < b.distance_m : a.triangle < b.triangle;
  });
  size_t kept = 0;
  for (size_t k = 0; k < hits.size(); ++k) {
    bool repeated = false;
    const double tolerance = 1e-6 * (1.0 + hits[k].distance_m);
    for (size_t j = kept; j-- > 0;) {
      if (hits[k].distance_m - hits[j].distance_m > tolerance) break;
      if (dot(hits[k].normal, hits[j].normal) > 0.999) {
        repeated = true;
        break;
      }
    }
    if (!repeated) hits[kept++] = hits[k];
  }
  hits.resize(kept);
}

std::vector<RayHit> RayCaster::allHits(Vec3 origin, Vec3 dir, double max_dist_m) const {
  std::vector<RayHit> hits;
  allHits(origin, dir, max_dist_m, hits);
  return hits;
}

std::optional<RayHit> RayCaster::firstHit(Vec3 origin, Vec3 dir, double max_dist_m) const {
  if (!impl_ || impl_->triangle_count == 0) return std::nullopt;
  RTCRayHit ray_hit;
  if (!makeRay(origin, dir, max_dist_m, ray_hit)) return std::nullopt;
  CollectContext context;
  rtcInitIntersectContext(&context.base);
  rtcIntersect1(impl_->scene, &context.base, &ray_hit);
  if (ray_hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  Vec3 n{ray_hit.hit.Ng_x, ray_hit.hit.Ng_y, ray_hit.hit.Ng_z};
  double len = length(n);
  if (len > 0) n = n * (1.0 / len);
  RayHit hit;
  hit.distance_m = ray_hit.ray.tfar;
  hit.normal = n;
  hit.normal_z = n.z;
  hit.triangle = ray_hit.hit.primID;
  return hit;
}


// --- SceneRayCaster -----------------------------------------------------------------------------

namespace {

/// A bottom-level scene of one mesh.
struct Blas {
  RTCScene scene = nullptr;
  ~Blas() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

Result<std::shared_ptr<Blas>> buildBlas(const Mesh& mesh) {
  Result<RTCScene> scene = newTriangleScene(mesh.positions.data(), mesh.vertexCount(),
                                            mesh.indices.data(), mesh.triangleCount(), {});
  if (!scene) return scene.error();
  auto blas = std::make_shared<Blas>();
  blas->scene = *scene;
  return blas;
}

struct CacheEntry {
  std::weak_ptr<const Mesh> mesh;
  std::shared_ptr<Blas> blas;
};
std::mutex g_cache_mutex;
std::map<const Mesh*, CacheEntry> g_cache;

Result<std::shared_ptr<Blas>> cachedBlas(const std::shared_ptr<const Mesh>& mesh) {
  std::lock_guard<std::mutex> lock(g_cache_mutex);
  for (auto it = g_cache.begin(); it != g_cache.end();) {
    it = it->second.mesh.expired() ? g_cache.erase(it) : std::next(it);
  }
  if (auto it = g_cache.find(mesh.get()); it != g_cache.end()) return it->second.blas;
  Result<std::shared_ptr<Blas>> blas = buildBlas(*mesh);
  if (!blas) return blas.error();
  g_cache[mesh.get()] = {mesh, *blas};
  return *blas;
}

}  // namespace

struct SceneRayCaster::Impl {
  RTCScene scene = nullptr;
  std::vector<std::shared_ptr<Blas>> blases;
  std::vector<int> instance_of_geometry;  ///< Embree instance id -> caller's index.
  std::vector<RayInstance> instances;
  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }

  SceneRayHit toHit(const RTCRayHit& rh, double length) const {
    SceneRayHit hit;
    const unsigned id = rh.hit.instID[0];
    hit.instance = id < instance_of_geometry.size() ? instance_of_geometry[id] : -1;
    hit.distance_m = rh.ray.tfar * length;
    hit.triangle = rh.hit.primID;
    if (hit.instance >= 0) {
      const RayInstance& inst = instances[static_cast<size_t>(hit.instance)];
      const double nx = rh.hit.Ng_x / inst.scale.x, ny = rh.hit.Ng_y / inst.scale.y,
                   nz = rh.hit.Ng_z / inst.scale.z;
      const double c = std::cos(inst.yaw_rad), s = std::sin(inst.yaw_rad);
      Vec3 n{c * nx - s * ny, s * nx + c * ny, nz};
      const double l = kb::length(n);
      hit.normal = l > 0 ? n * (1 / l) : Vec3{0, 0, 1};
    }
    return hit;
  }
};

SceneRayCaster::SceneRayCaster(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneRayCaster::SceneRayCaster(SceneRayCaster&&) noexcept = default;
SceneRayCaster& SceneRayCaster::operator=(SceneRayCaster&&) noexcept = default;
SceneRayCaster::~SceneRayCaster() = default;

Result<SceneRayCaster> SceneRayCaster::build(const std::vector<RayInstance>& instances) {
  Result<RTCDevice> device_or = device();
  if (!device_or) return device_or.error();
  RTCDevice dev = *device_or;
  auto impl = std::make_unique<Impl>();
  impl->instances = instances;
  impl->scene = rtcNewScene(dev);
  if (impl->scene == nullptr) return fail(takeEmbreeError(dev, "creating the scene"));
  rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_LOW);
  for (size_t i = 0; i < instances.size(); ++i) {
    const RayInstance& inst = instances[i];
    if (!inst.mesh || inst.mesh->triangleCount() == 0) continue;
    Result<std::shared_ptr<Blas>> blas = cachedBlas(inst.mesh);
    if (!blas) return blas.error();
    impl->blases.push_back(*blas);

    // Column-major 3x4: columns are the images of the mesh axes, then the translation.
    const double c = std::cos(inst.yaw_rad), s = std::sin(inst.yaw_rad);
    const Vec3 sc = inst.scale, o = inst.mesh_origin;
    const float xfm[12] = {static_cast<float>(c * sc.x),
                           static_cast<float>(s * sc.x),
                           0,
                           static_cast<float>(-s * sc.y),
                           static_cast<float>(c * sc.y),
                           0,
                           0,
                           0,
                           static_cast<float>(sc.z),
                           static_cast<float>(inst.position.x - (c * sc.x * o.x - s * sc.y * o.y)),
                           static_cast<float>(inst.position.y - (s * sc.x * o.x + c * sc.y * o.y)),
                           static_cast<float>(inst.position.z - sc.z * o.z)};
    RTCGeometry geometry = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_INSTANCE);
    if (geometry == nullptr) return fail(takeEmbreeError(dev, "creating an instance"));
    rtcSetGeometryInstancedScene(geometry, (*blas)->scene);
    rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(geometry);
    const unsigned id = rtcAttachGeometry(impl->scene, geometry);
    rtcReleaseGeometry(geometry);
    if (impl->instance_of_geometry.size() <= id) impl->instance_of_geometry.resize(id + 1, -1);
    impl->instance_of_geometry[id] = static_cast<int>(i);
  }
  rtcCommitScene(impl->scene);
  if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) return fail(takeEmbreeError(dev, "building the scene"));
  return SceneRayCaster(std::move(impl));
}

namespace {

/// An Embree ray from `origin` along `dir` / `length` up to `tfar`, for the scene caster and the
/// crossing counter (RayCaster's makeRay() normalises by a reciprocal, which its analyses keep).
RTCRayHit rayAlong(Vec3 origin, Vec3 dir, double length, float tfar) {
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x);
  rh.ray.org_y = static_cast<float>(origin.y);
  rh.ray.org_z = static_cast<float>(origin.z);
  rh.ray.dir_x = static_cast<float>(dir.x / length);
  rh.ray.dir_y = static_cast<float>(dir.y / length);
  rh.ray.dir_z = static_cast<float>(dir.z / length);
  rh.ray.tnear = 0;
  rh.ray.tfar = tfar;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace

std::optional<SceneRayHit> SceneRayCaster::firstHit(Vec3 origin, Vec3 dir,
                                                    double max_distance_m) const {
  const double length = kb::length(dir);
  if (length <= 0) return std::nullopt;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = rayAlong(origin, dir, length, static_cast<float>(max_distance_m));
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  SceneRayHit hit = impl_->toHit(rh, 1.0);
  if (hit.instance < 0) return std::nullopt;
  return hit;
}

void SceneRayCaster::firstHits(Vec3 origin, const std::vector<float>& dirs,
                               double max_distance_m, std::vector<SceneRayHit>& hits) const {
  const size_t n = dirs.size() / 3;
  hits.assign(n, SceneRayHit{});
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (size_t i = 0; i < n; ++i) {
    const float dx = dirs[3 * i], dy = dirs[3 * i + 1], dz = dirs[3 * i + 2];
    const double length = std::sqrt(double(dx) * dx + double(dy) * dy + double(dz) * dz);
    if (length <= 0) continue;
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(origin.x);
    rh.ray.org_y = static_cast<float>(origin.y);
    rh.ray.org_z = static_cast<float>(origin.z);
    rh.ray.dir_x = dx, rh.ray.dir_y = dy, rh.ray.dir_z = dz;
    rh.ray.tnear = 0;
    rh.ray.tfar = static_cast<float>(max_distance_m / length);
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    hits[i] = impl_->toHit(rh, length);
  }
}

// --- RayCrossingCounter --------------------------------------------------------------------------

namespace {

/// The intersect context carries the count; the filter counts each hit and rejects it, so that
/// traversal goes on to every triangle along the ray.
struct CountingContext {
  RTCIntersectContext context;
  int count = 0;
};

void countHit(const RTCFilterFunctionNArguments* args) {
  auto* c = reinterpret_cast<CountingContext*>(const_cast<RTCIntersectContext*>(args->context));
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    ++c->count;
    args->valid[i] = 0;
  }
}

}  // namespace

struct RayCrossingCounter::Impl {
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

RayCrossingCounter::RayCrossingCounter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RayCrossingCounter::RayCrossingCounter(RayCrossingCounter&&) noexcept = default;
RayCrossingCounter& RayCrossingCounter::operator=(RayCrossingCounter&&) noexcept = default;
RayCrossingCounter::~RayCrossingCounter() = default;

Result<RayCrossingCounter> RayCrossingCounter::build(const std::vector<float>& xyz) {
  const size_t triangles = xyz.size() / 9;
  Result<RTCScene> scene =
      newTriangleScene(xyz.data(), 3 * triangles, nullptr, triangles, {/*robust=*/true, countHit});
  if (!scene) return scene.error();
  auto impl = std::make_unique<Impl>();
  impl->scene = *scene;
  return RayCrossingCounter(std::move(impl));
}

int RayCrossingCounter::crossings(Vec3 origin, Vec3 dir) const {
  const double length = kb::length(dir);
  if (length <= 0) return 0;
  CountingContext c;
  rtcInitIntersectContext(&c.context);
  RTCRayHit rh = rayAlong(origin, dir, length, std::numeric_limits<float>::infinity());
  rtcIntersect1(impl_->scene, &c.context, &rh);
  return c.count;
}

}  // namespace kb
