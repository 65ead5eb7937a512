#pragma once
// The geometry of a base mesh that the field solvers, the cover build and the cover's
// verification all read: face frames, the transport across each edge, each corner's angle and
// each vertex's angle defect. Measured once per mesh and shared read-only (a scene edit that
// keeps the mesh, such as moving a singularity, recomputes none of it). Each figure is the
// one the free functions give (face_frames, edge_transport, corner_angle, angle_defects),
// bit for bit: the defects are summed from the stored corner angles in angle_defects' order.
#include <memory>
#include <vector>

#include "core/field/face_frames.h"

namespace bcs {

struct BaseGeometry {
  FaceFrames frames;
  std::vector<double> transport;     // per edge, canonical direction (transport.h)
  std::vector<double> corner_angle;  // per halfedge: the angle of face(h) at tail(h)
  std::vector<double> defects;       // per vertex
};

// Throws MeshError for a degenerate face (face_frames).
std::shared_ptr<const BaseGeometry> measure_base_geometry(const SurfaceMesh& mesh);

}  // namespace bcs
