// The Embree wrapper of generate: the only file of the library that includes Embree.
//
// One RTCDevice per process (a function-local static; its error callback keeps the last
// message so a failed build can return it). Bottom-level scenes are cached by mesh address,
// with a weak pointer to detect a mesh that died (and an address reused); the top-level scene
// of a SceneRayCaster holds shared references to the bottom levels it instances. Normals of
// instance hits come back in the mesh frame and are carried to the world with Rz * S^-1.
#include "generate/raycast_embree.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <string>

namespace generate {

namespace {

std::mutex g_error_mutex;
std::string g_last_error;

void onEmbreeError(void*, RTCError code, const char* message) {
  std::lock_guard<std::mutex> lock(g_error_mutex);
  g_last_error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                 (message != nullptr ? message : "(no message)");
}

std::string lastError(const char* what) {
  std::lock_guard<std::mutex> lock(g_error_mutex);
  return std::string(what) + ": " + (g_last_error.empty() ? "Embree failed" : g_last_error);
}

struct Device {
  RTCDevice device = nullptr;
  Device() {
    device = rtcNewDevice("verbose=0");
    if (device != nullptr) rtcSetDeviceErrorFunction(device, onEmbreeError, nullptr);
  }
  ~Device() {
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

RTCDevice device() {
  static Device shared;
  return shared.device;
}

/// A bottom-level scene of one mesh.
struct Blas {
  RTCScene scene = nullptr;
  ~Blas() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

kb::Result<std::shared_ptr<Blas>> buildBlas(const ModelMesh& mesh) {
  RTCDevice dev = device();
  if (dev == nullptr) return kb::fail("could not create the Embree device");
  auto blas = std::make_shared<Blas>();
  blas->scene = rtcNewScene(dev);
  if (blas->scene == nullptr) return kb::fail(lastError("creating a scene"));
  rtcSetSceneBuildQuality(blas->scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geometry = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (geometry == nullptr) return kb::fail(lastError("creating a geometry"));
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertexCount()));
  auto* indices = static_cast<uint32_t*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(uint32_t), mesh.triangleCount()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    return kb::fail(lastError("allocating mesh buffers"));
  }
  std::copy(mesh.positions.begin(), mesh.positions.end(), vertices);
  std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(blas->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(blas->scene);
  if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) return kb::fail(lastError("building a mesh scene"));
  return blas;
}

struct CacheEntry {
  std::weak_ptr<const ModelMesh> mesh;
  std::shared_ptr<Blas> blas;
};
std::mutex g_cache_mutex;
std::map<const ModelMesh*, CacheEntry> g_cache;

kb::Result<std::shared_ptr<Blas>> cachedBlas(const std::shared_ptr<const ModelMesh>& mesh) {
  std::lock_guard<std::mutex> lock(g_cache_mutex);
  for (auto it = g_cache.begin(); it != g_cache.end();) {
    it = it->second.mesh.expired() ? g_cache.erase(it) : std::next(it);
  }
  if (auto it = g_cache.find(mesh.get()); it != g_cache.end()) return it->second.blas;
  kb::Result<std::shared_ptr<Blas>> blas = buildBlas(*mesh);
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
      kb::Vec3 n{c * nx - s * ny, s * nx + c * ny, nz};
      const double l = kb::length(n);
      hit.normal = l > 0 ? n * (1 / l) : kb::Vec3{0, 0, 1};
    }
    return hit;
  }
};

SceneRayCaster::SceneRayCaster(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneRayCaster::SceneRayCaster(SceneRayCaster&&) noexcept = default;
SceneRayCaster& SceneRayCaster::operator=(SceneRayCaster&&) noexcept = default;
SceneRayCaster::~SceneRayCaster() = default;

kb::Result<SceneRayCaster> SceneRayCaster::build(const std::vector<RayInstance>& instances) {
  RTCDevice dev = device();
  if (dev == nullptr) return kb::fail("could not create the Embree device");
  auto impl = std::make_unique<Impl>();
  impl->instances = instances;
  impl->scene = rtcNewScene(dev);
  if (impl->scene == nullptr) return kb::fail(lastError("creating the scene"));
  rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_LOW);
  for (size_t i = 0; i < instances.size(); ++i) {
    const RayInstance& inst = instances[i];
    if (!inst.mesh || inst.mesh->triangleCount() == 0) continue;
    kb::Result<std::shared_ptr<Blas>> blas = cachedBlas(inst.mesh);
    if (!blas) return blas.error();
    impl->blases.push_back(*blas);

    // Column-major 3x4: columns are the images of the mesh axes, then the translation.
    const double c = std::cos(inst.yaw_rad), s = std::sin(inst.yaw_rad);
    const kb::Vec3 sc = inst.scale, o = inst.mesh_origin;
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
    if (geometry == nullptr) return kb::fail(lastError("creating an instance"));
    rtcSetGeometryInstancedScene(geometry, (*blas)->scene);
    rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(geometry);
    const unsigned id = rtcAttachGeometry(impl->scene, geometry);
    rtcReleaseGeometry(geometry);
    if (impl->instance_of_geometry.size() <= id) impl->instance_of_geometry.resize(id + 1, -1);
    impl->instance_of_geometry[id] = static_cast<int>(i);
  }
  rtcCommitScene(impl->scene);
  if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) return kb::fail(lastError("building the scene"));
  return SceneRayCaster(std::move(impl));
}

std::optional<SceneRayHit> SceneRayCaster::firstHit(kb::Vec3 origin, kb::Vec3 dir,
                                                    double max_distance_m) const {
  const double length = kb::length(dir);
  if (length <= 0) return std::nullopt;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x);
  rh.ray.org_y = static_cast<float>(origin.y);
  rh.ray.org_z = static_cast<float>(origin.z);
  rh.ray.dir_x = static_cast<float>(dir.x / length);
  rh.ray.dir_y = static_cast<float>(dir.y / length);
  rh.ray.dir_z = static_cast<float>(dir.z / length);
  rh.ray.tnear = 0;
  rh.ray.tfar = static_cast<float>(max_distance_m);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  SceneRayHit hit = impl_->toHit(rh, 1.0);
  if (hit.instance < 0) return std::nullopt;
  return hit;
}

void SceneRayCaster::firstHits(kb::Vec3 origin, const std::vector<float>& dirs,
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

kb::Result<RayCrossingCounter> RayCrossingCounter::build(const std::vector<float>& xyz) {
  RTCDevice dev = device();
  if (dev == nullptr) return kb::fail("could not create the Embree device");
  auto impl = std::make_unique<Impl>();
  impl->scene = rtcNewScene(dev);
  if (impl->scene == nullptr) return kb::fail(lastError("creating a scene"));
  rtcSetSceneFlags(impl->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_MEDIUM);
  const size_t triangles = xyz.size() / 9;
  RTCGeometry geometry = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (geometry == nullptr) return kb::fail(lastError("creating a geometry"));
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), 3 * triangles));
  auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(uint32_t), triangles));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    return kb::fail(lastError("allocating mesh buffers"));
  }
  std::copy(xyz.begin(), xyz.begin() + static_cast<std::ptrdiff_t>(9 * triangles), vertices);
  for (uint32_t k = 0; k < 3 * triangles; ++k) indices[k] = k;
  rtcSetGeometryIntersectFilterFunction(geometry, countHit);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl->scene);
  if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) return kb::fail(lastError("building a crossing counter"));
  return RayCrossingCounter(std::move(impl));
}

int RayCrossingCounter::crossings(kb::Vec3 origin, kb::Vec3 dir) const {
  const double length = kb::length(dir);
  if (length <= 0) return 0;
  CountingContext c;
  rtcInitIntersectContext(&c.context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x);
  rh.ray.org_y = static_cast<float>(origin.y);
  rh.ray.org_z = static_cast<float>(origin.z);
  rh.ray.dir_x = static_cast<float>(dir.x / length);
  rh.ray.dir_y = static_cast<float>(dir.y / length);
  rh.ray.dir_z = static_cast<float>(dir.z / length);
  rh.ray.tnear = 0;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &c.context, &rh);
  return c.count;
}

}  // namespace generate
