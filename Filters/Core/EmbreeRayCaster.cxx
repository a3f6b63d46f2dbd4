#include "EmbreeRayCaster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fcr
{

struct EmbreeRayCaster::Scene
{
  RTCDevice Device = nullptr;
  RTCScene Handle = nullptr;
  /// The mesh face of each Embree primitive (zero-area faces are left out of the scene).
  LargeVector<Index> Faces;
};

EmbreeRayCaster::EmbreeRayCaster(const TriangleMesh& mesh, RaySceneQuality quality)
  : Impl(std::make_unique<Scene>())
{
  this->Impl->Device = rtcNewDevice(nullptr);
  if (!this->Impl->Device)
  {
    throw std::runtime_error("Embree could not create a device (error " +
      std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  }
  this->Impl->Handle = rtcNewScene(this->Impl->Device);
  const RTCBuildQuality build = quality == RaySceneQuality::FastBuild ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM;
  rtcSetSceneBuildQuality(this->Impl->Handle, build);
  RTCGeometry geometry = rtcNewGeometry(this->Impl->Device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
    geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.Points.size()));
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      vertices[3 * i + axis] = static_cast<float>(mesh.Points[i][axis]);
    }
  }
  LargeVector<Index>& faces = this->Impl->Faces;
  faces.reserve(static_cast<std::size_t>(mesh.FaceCount()));
  for (Index f = 0; f < mesh.FaceCount(); ++f)
  {
    if (mesh.Area(f) > 0.0)
    {
      faces.push_back(f);
    }
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
    geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), faces.size()));
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    for (int corner = 0; corner < 3; ++corner)
    {
      indices[3 * i + corner] = static_cast<unsigned>(mesh.Triangles[faces[i]][corner]);
    }
  }
  rtcSetGeometryBuildQuality(geometry, build);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(this->Impl->Handle, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(this->Impl->Handle);
}

EmbreeRayCaster::~EmbreeRayCaster()
{
  if (this->Impl->Handle)
  {
    rtcReleaseScene(this->Impl->Handle);
  }
  if (this->Impl->Device)
  {
    rtcReleaseDevice(this->Impl->Device);
  }
}

bool EmbreeRayCaster::Occluded(const Vector3& from, const Vector3& to, double margin) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = static_cast<float>(from.x());
  ray.org_y = static_cast<float>(from.y());
  ray.org_z = static_cast<float>(from.z());
  // The direction is the whole segment, so t runs from 0 to 1 along it.
  ray.dir_x = static_cast<float>(to.x() - from.x());
  ray.dir_y = static_cast<float>(to.y() - from.y());
  ray.dir_z = static_cast<float>(to.z() - from.z());
  ray.tnear = static_cast<float>(margin);
  ray.tfar = static_cast<float>(1.0 - margin);
  ray.time = 0.0f;
  ray.mask = std::numeric_limits<unsigned>::max();
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(this->Impl->Handle, &context, &ray);
  return ray.tfar < 0.0f; // Embree sets tfar to -inf on a hit
}

namespace
{
constexpr int PacketWidth = 16;

/// Slot j of a packet: the ray origin + t direction for t in [tnear, tfar].
void SetPacketRay(RTCRay16& rays, int j, const Vector3& origin, const Vector3& direction, float tnear, float tfar)
{
  rays.org_x[j] = static_cast<float>(origin.x());
  rays.org_y[j] = static_cast<float>(origin.y());
  rays.org_z[j] = static_cast<float>(origin.z());
  rays.dir_x[j] = static_cast<float>(direction.x());
  rays.dir_y[j] = static_cast<float>(direction.y());
  rays.dir_z[j] = static_cast<float>(direction.z());
  rays.tnear[j] = tnear;
  rays.tfar[j] = tfar;
  rays.time[j] = 0.0f;
  rays.mask[j] = std::numeric_limits<unsigned>::max();
  rays.id[j] = static_cast<unsigned>(j);
  rays.flags[j] = 0;
}

/// Traces `count` rays in packets: fill(j, i) sets packet slot j to ray i, trace(valid) traces
/// the packet, read(j, i) takes ray i's answer from slot j.
template <typename Fill, typename Trace, typename Read>
void InPackets(int count, Fill&& fill, Trace&& trace, Read&& read)
{
  alignas(64) int valid[PacketWidth];
  for (int first = 0; first < count; first += PacketWidth)
  {
    const int n = std::min(PacketWidth, count - first);
    for (int j = 0; j < PacketWidth; ++j)
    {
      valid[j] = j < n ? -1 : 0;
      if (j < n)
      {
        fill(j, first + j);
      }
    }
    trace(valid);
    for (int j = 0; j < n; ++j)
    {
      read(j, first + j);
    }
  }
}
} // namespace

void EmbreeRayCaster::OccludedSegments(
  int count, const Vector3* from, const Vector3* to, bool* occluded, double margin) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) RTCRay16 rays;
  InPackets(
    count,
    [&](int j, int i) {
      // As Occluded: the direction is the whole segment, so t runs from 0 to 1 along it.
      SetPacketRay(rays, j, from[i], to[i] - from[i], static_cast<float>(margin), static_cast<float>(1.0 - margin));
    },
    [&](const int* valid) { rtcOccluded16(valid, this->Impl->Handle, &context, &rays); },
    [&](int j, int i) { occluded[i] = rays.tfar[j] < 0.0f; }); // Embree sets tfar to -inf on a hit
}

void EmbreeRayCaster::ClosestHits(int count, const Vector3* origins, const Vector3* directions, RayHit* hits) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) RTCRayHit16 rays;
  InPackets(
    count,
    [&](int j, int i) {
      // As ClosestHit without a face left out.
      SetPacketRay(rays.ray, j, origins[i], directions[i], 0.0f, std::numeric_limits<float>::infinity());
      rays.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
      rays.hit.primID[j] = RTC_INVALID_GEOMETRY_ID;
      rays.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
    },
    [&](const int* valid) { rtcIntersect16(valid, this->Impl->Handle, &context, &rays); },
    [&](int j, int i) {
      hits[i] = rays.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID
        ? RayHit()
        : RayHit{ this->Impl->Faces[rays.hit.primID[j]], static_cast<double>(rays.ray.tfar[j]) };
    });
}

RayHit EmbreeRayCaster::ClosestHit(const Vector3& origin, const Vector3& direction, Index ignore, double far) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query;
  query.ray.org_x = static_cast<float>(origin.x());
  query.ray.org_y = static_cast<float>(origin.y());
  query.ray.org_z = static_cast<float>(origin.z());
  query.ray.dir_x = static_cast<float>(direction.x());
  query.ray.dir_y = static_cast<float>(direction.y());
  query.ray.dir_z = static_cast<float>(direction.z());
  query.ray.tnear = 0.0f;
  query.ray.time = 0.0f;
  query.ray.mask = std::numeric_limits<unsigned>::max();
  query.ray.id = 0;
  query.ray.flags = 0;
  // A flat face meets a ray at most once: when it is the ignored one, go on past it once.
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    query.ray.tfar = std::isfinite(far) ? static_cast<float>(far) : std::numeric_limits<float>::infinity();
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.primID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(this->Impl->Handle, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    {
      return RayHit();
    }
    const Index face = this->Impl->Faces[query.hit.primID];
    if (face != ignore)
    {
      return RayHit{ face, static_cast<double>(query.ray.tfar) };
    }
    query.ray.tnear = std::nextafter(query.ray.tfar, std::numeric_limits<float>::infinity());
  }
  return RayHit();
}

} // namespace fcr
