// The Embree wrapper: the only file of the project that includes Embree.
//
// One RTCDevice per process, created on first use (a function-local static, so creation is
// thread-safe) and released at exit; its error callback stores the message per thread so a
// failing build() can return it instead of printing. Each RayCaster owns one RTCScene with a
// single triangle geometry. allHits() collects every crossing in one traversal: the
// geometry's intersection filter appends the candidate hit to a buffer carried in an extended
// intersect context and rejects it, so Embree keeps traversing. firstHit() passes a context
// without a buffer and the same filter accepts everything.
#include "kbuild/raycast_embree.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

namespace kbuild {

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
    kb::Vec3 n{RTCHitN_Ng_x(args->hit, args->N, i), RTCHitN_Ng_y(args->hit, args->N, i),
               RTCHitN_Ng_z(args->hit, args->N, i)};
    double len = kb::length(n);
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

kb::Result<RayCaster> RayCaster::build(const Mesh& mesh) {
  // Validate the input.
  if (mesh.positions.size() % 3 != 0) {
    return kb::fail("mesh positions are not a multiple of 3 floats");
  }
  if (mesh.indices.size() % 3 != 0) return kb::fail("mesh indices are not a multiple of 3");
  const size_t vertex_count = mesh.vertexCount();
  const size_t triangle_count = mesh.triangleCount();
  for (float p : mesh.positions) {
    if (!finite(p)) return kb::fail("mesh has a non-finite vertex position");
  }
  for (uint32_t i : mesh.indices) {
    if (i >= vertex_count) {
      return kb::fail("mesh index " + std::to_string(i) + " is out of range (" +
                      std::to_string(vertex_count) + " vertices)");
    }
  }

  SharedDevice& shared = sharedDevice();
  if (shared.device == nullptr) return kb::fail(shared.creation_error);
  RTCDevice device = shared.device;

  auto impl = std::make_unique<Impl>();
  impl->triangle_count = triangle_count;
  impl->scene = rtcNewScene(device);
  if (impl->scene == nullptr) return kb::fail(takeEmbreeError(device, "creating a scene"));
  rtcSetSceneFlags(impl->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_MEDIUM);

  // One triangle geometry with copies of the positions and indices.
  if (triangle_count > 0) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (geometry == nullptr) return kb::fail(takeEmbreeError(device, "creating a geometry"));
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertex_count));
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), triangle_count));
    if (vertices == nullptr || indices == nullptr) {
      rtcReleaseGeometry(geometry);
      return kb::fail(takeEmbreeError(device, "allocating geometry buffers"));
    }
    std::copy(mesh.positions.begin(), mesh.positions.end(), vertices);
    std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
    rtcSetGeometryIntersectFilterFunction(geometry, collectFilter);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl->scene);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) {
    return kb::fail(takeEmbreeError(device, "building the ray-casting scene"));
  }
  return RayCaster(std::move(impl));
}

namespace {

// Fills an Embree ray; returns false when the query cannot hit anything.
bool makeRay(kb::Vec3 origin, kb::Vec3 dir, double max_dist_m, RTCRayHit& ray_hit) {
  double len = kb::length(dir);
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

void RayCaster::allHits(kb::Vec3 origin, kb::Vec3 dir, double max_dist_m,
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
      if (kb::dot(hits[k].normal, hits[j].normal) > 0.999) {
        repeated = true;
        break;
      }
    }
    if (!repeated) hits[kept++] = hits[k];
  }
  hits.resize(kept);
}

std::vector<RayHit> RayCaster::allHits(kb::Vec3 origin, kb::Vec3 dir, double max_dist_m) const {
  std::vector<RayHit> hits;
  allHits(origin, dir, max_dist_m, hits);
  return hits;
}

std::optional<RayHit> RayCaster::firstHit(kb::Vec3 origin, kb::Vec3 dir, double max_dist_m) const {
  if (!impl_ || impl_->triangle_count == 0) return std::nullopt;
  RTCRayHit ray_hit;
  if (!makeRay(origin, dir, max_dist_m, ray_hit)) return std::nullopt;
  CollectContext context;
  rtcInitIntersectContext(&context.base);
  rtcIntersect1(impl_->scene, &context.base, &ray_hit);
  if (ray_hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  kb::Vec3 n{ray_hit.hit.Ng_x, ray_hit.hit.Ng_y, ray_hit.hit.Ng_z};
  double len = kb::length(n);
  if (len > 0) n = n * (1.0 / len);
  RayHit hit;
  hit.distance_m = ray_hit.ray.tfar;
  hit.normal = n;
  hit.normal_z = n.z;
  hit.triangle = ray_hit.hit.primID;
  return hit;
}

}  // namespace kbuild
