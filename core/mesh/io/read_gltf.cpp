// glTF 2.0 through tinygltf: every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN)
// of the default scene (else scene 0, else every mesh untransformed), with node transforms
// applied. tinygltf parses the JSON and decodes buffers; it does not check that accessors lie
// inside their buffers, so every accessor is bounds-checked here before it is read.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/mesh/io/mesh_readers.h"

namespace bcs::detail {

namespace {

constexpr int kMaxNodeDepth = 1000;

// The first line of a loader message, for a one-line refusal: it ends at a CR as well as an
// LF (a fuzzed buffer URI held a CR), and other control characters become spaces.
std::string first_line(const std::string& s) {
  std::string line = s.substr(0, s.find_first_of("\r\n"));
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  if (line.size() > 200) line = line.substr(0, 200) + "...";
  return line.empty() ? "unknown error" : line;
}

// Geometry only: images are neither decoded nor needed.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                  const unsigned char*, int, void*) {
  return true;
}

// A memory load has no folder: external buffers are refused (never looked up in the cwd).
bool no_file(const std::string&, void*) { return false; }
std::string same_path(const std::string& p, void*) { return p; }
bool no_read(std::vector<unsigned char>*, std::string* err, const std::string&, void*) {
  if (err) *err = "no file system";
  return false;
}
bool no_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}
// A file load looks for external buffers next to the .gltf only (tinygltf would also try the
// current directory, which could silently pick up an unrelated file of the same name).
bool exists_beside(const std::string& path, void* base_dir) {
  const std::string& dir = *static_cast<const std::string*>(base_dir);
  const std::string prefix = !dir.empty() && dir.back() == '/' ? dir : dir + "/";
  return path.rfind(prefix, 0) == 0 && tinygltf::FileExists(path, nullptr);
}

class Extractor {
 public:
  Extractor(const tinygltf::Model& model, const std::string& source) : m_(model), source_(source) {}

  void add_scene_or_meshes() {
    if (!m_.scenes.empty()) {
      const int s = m_.defaultScene >= 0 && m_.defaultScene < static_cast<int>(m_.scenes.size())
                        ? m_.defaultScene : 0;
      on_path_.assign(m_.nodes.size(), false);
      for (int n : m_.scenes[s].nodes) add_node(n, Eigen::Matrix4d::Identity(), 0);
    } else {
      for (int i = 0; i < static_cast<int>(m_.meshes.size()); ++i) add_mesh(i, Eigen::Matrix4d::Identity());
    }
  }
  TriangleSoup take() { return std::move(soup_); }

 private:
  static Eigen::Matrix4d local_transform(const tinygltf::Node& n) {
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    if (n.matrix.size() == 16) {
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) t(r, c) = n.matrix[4 * c + r];  // column-major
      return t;
    }
    if (n.scale.size() == 3) t = Eigen::Vector4d(n.scale[0], n.scale[1], n.scale[2], 1).asDiagonal();
    if (n.rotation.size() == 4) {
      const Eigen::Quaterniond q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
      Eigen::Matrix4d r = Eigen::Matrix4d::Identity();
      r.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
      t = r * t;
    }
    if (n.translation.size() == 3) {
      Eigen::Matrix4d tr = Eigen::Matrix4d::Identity();
      tr.topRightCorner<3, 1>() = Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]);
      t = tr * t;
    }
    return t;
  }

  void add_node(int n, const Eigen::Matrix4d& parent, int depth) {
    if (n < 0 || n >= static_cast<int>(m_.nodes.size()))
      fail(source_, "scene refers to node " + std::to_string(n) + ", which does not exist");
    if (on_path_[n]) fail(source_, "node " + std::to_string(n) + " is its own ancestor (a cycle in the node hierarchy)");
    if (depth > kMaxNodeDepth) fail(source_, "node hierarchy deeper than " + std::to_string(kMaxNodeDepth));
    on_path_[n] = true;
    const tinygltf::Node& node = m_.nodes[n];
    const Eigen::Matrix4d world = parent * local_transform(node);
    if (node.mesh >= 0) add_mesh(node.mesh, world);
    for (int c : node.children) add_node(c, world, depth + 1);
    on_path_[n] = false;
  }

  // Where an accessor's elements start and how far apart they are, after checking that all
  // `count` of them lie inside the buffer view and the buffer.
  struct View {
    const unsigned char* data;
    std::size_t stride;
    std::size_t count;
    int component_type;
  };
  View accessor_view(int index, int want_type, const std::string& what) const {
    if (index < 0 || index >= static_cast<int>(m_.accessors.size()))
      fail(source_, what + " refers to accessor " + std::to_string(index) + ", which does not exist");
    const tinygltf::Accessor& a = m_.accessors[index];
    const std::string name = what + " (accessor " + std::to_string(index) + ")";
    if (a.sparse.isSparse) fail(source_, name + " is sparse, which is not supported");
    if (a.type != want_type) fail(source_, name + " has the wrong element type");
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m_.bufferViews.size()))
      fail(source_, name + " has no valid buffer view");
    const tinygltf::BufferView& bv = m_.bufferViews[a.bufferView];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m_.buffers.size()))
      fail(source_, name + ": buffer view " + std::to_string(a.bufferView) + " has no valid buffer");
    const std::vector<unsigned char>& buf = m_.buffers[bv.buffer].data;
    const int stride = a.ByteStride(bv);
    const int comp = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    const int ncomp = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    if (stride <= 0 || comp <= 0 || ncomp <= 0) fail(source_, name + " has an invalid component type or stride");
    const std::uint64_t elem = static_cast<std::uint64_t>(comp) * ncomp;
    if (bv.byteOffset > buf.size() || bv.byteLength > buf.size() - bv.byteOffset)
      fail(source_, "buffer view " + std::to_string(a.bufferView) + " runs past the end of its buffer (" +
                        std::to_string(buf.size()) + " bytes)");
    const std::uint64_t avail = bv.byteLength;
    const std::uint64_t count = a.count;
    // Checked in this order so that nothing overflows, whatever count the file claims.
    const bool fits = count == 0 || (a.byteOffset <= avail && elem <= avail - a.byteOffset &&
                                     (count - 1) <= (avail - a.byteOffset - elem) / static_cast<std::uint64_t>(stride));
    if (!fits)
      fail(source_, name + " declares " + std::to_string(a.count) + " elements, more than its buffer view's " +
                        std::to_string(bv.byteLength) + " bytes hold (corrupt or truncated file)");
    return {buf.data() + bv.byteOffset + a.byteOffset, static_cast<std::size_t>(stride),
            static_cast<std::size_t>(count), a.componentType};
  }

  void add_mesh(int mesh_index, const Eigen::Matrix4d& world) {
    if (mesh_index < 0 || mesh_index >= static_cast<int>(m_.meshes.size()))
      fail(source_, "a node refers to mesh " + std::to_string(mesh_index) + ", which does not exist");
    const tinygltf::Mesh& mesh = m_.meshes[mesh_index];
    // A mirroring transform turns counter-clockwise faces clockwise (glTF spec, "Meshes").
    const bool flip = world.topLeftCorner<3, 3>().determinant() < 0;
    for (int p = 0; p < static_cast<int>(mesh.primitives.size()); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN)
        continue;  // points and lines are not surfaces
      const std::string what = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) fail(source_, what + " has no POSITION attribute");
      const View v = accessor_view(pos->second, TINYGLTF_TYPE_VEC3, what + " POSITION");
      if (v.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail(source_, what + " POSITION is not FLOAT (quantized positions are not supported)");
      const std::size_t base = soup_.positions.size();
      if (v.count > static_cast<std::size_t>(std::numeric_limits<int>::max()) - base)
        fail(source_, "too many vertices");
      soup_.positions.reserve(base + v.count);
      for (std::size_t i = 0; i < v.count; ++i) {
        float x[3];
        std::memcpy(x, v.data + i * v.stride, sizeof x);
        const Eigen::Vector4d w = world * Eigen::Vector4d(x[0], x[1], x[2], 1.0);
        soup_.positions.emplace_back(w.x(), w.y(), w.z());
      }
      std::vector<std::uint32_t> idx = indices(prim, v.count, what);
      add_triangles(idx, mode, base, flip);
    }
  }

  std::vector<std::uint32_t> indices(const tinygltf::Primitive& prim, std::size_t num_vertices,
                                     const std::string& what) const {
    std::vector<std::uint32_t> idx;
    if (prim.indices < 0) {  // non-indexed: vertices in order
      idx.resize(num_vertices);
      for (std::size_t i = 0; i < num_vertices; ++i) idx[i] = static_cast<std::uint32_t>(i);
      return idx;
    }
    const View v = accessor_view(prim.indices, TINYGLTF_TYPE_SCALAR, what + " indices");
    idx.resize(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
      const unsigned char* e = v.data + i * v.stride;
      switch (v.component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: idx[i] = *e; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t s; std::memcpy(&s, e, 2); idx[i] = s; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t s; std::memcpy(&s, e, 4); idx[i] = s; break; }
        default: fail(source_, what + " indices are not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
      }
      if (idx[i] >= num_vertices)
        fail(source_, what + ": index " + std::to_string(idx[i]) + " (entry " + std::to_string(i) +
                          ") is out of range: the primitive has " + std::to_string(num_vertices) + " vertices");
    }
    return idx;
  }

  void add_triangles(const std::vector<std::uint32_t>& idx, int mode, std::size_t base, bool flip) {
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (flip) std::swap(b, c);
      soup_.triangles.push_back({static_cast<int>(base + a), static_cast<int>(base + b), static_cast<int>(base + c)});
    };
    const std::size_t n = idx.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (std::size_t i = 0; i + 2 < n; i += 3) add(idx[i], idx[i + 1], idx[i + 2]);
      return;
    }
    for (std::size_t i = 0; i + 2 < n; ++i) {
      std::uint32_t a, b, c;
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {  // every other triangle reversed (spec)
        a = idx[i + (i % 2)], b = idx[i + 1 - (i % 2)], c = idx[i + 2];
      } else {
        a = idx[0], b = idx[i + 1], c = idx[i + 2];
      }
      // Strips and fans join pieces with zero-area triangles: they are not faces.
      if (a == b || b == c || a == c) continue;
      add(a, b, c);
    }
  }

  const tinygltf::Model& m_;
  const std::string& source_;
  TriangleSoup soup_;
  std::vector<bool> on_path_;
};

}  // namespace

TriangleSoup parse_gltf(std::span<const std::uint8_t> bytes, bool binary, const std::string& source,
                        const std::string& base_dir) {
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail(source, "glTF files over 4 GB are not supported");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(ignore_image, nullptr);
  const bool from_memory = base_dir.empty();
  if (from_memory)
    loader.SetFsCallbacks({no_file, same_path, no_read, no_write, nullptr});
  else
    loader.SetFsCallbacks({exists_beside, tinygltf::ExpandFilePath, tinygltf::ReadWholeFile, no_write,
                           const_cast<std::string*>(&base_dir)});
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    const auto size = static_cast<unsigned int>(bytes.size());
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, base_dir)
                : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                             size, base_dir);
  } catch (const std::exception& e) {
    fail(source, std::string("invalid glTF: ") + first_line(e.what()));
  }
  if (!ok) {
    if (from_memory && err.find("File not found") != std::string::npos)
      fail(source, "refers to an external buffer file (" + first_line(err.substr(err.find(':') + 1)) +
                       "), which a memory load cannot read: use .glb or a .gltf with embedded buffers");
    fail(source, std::string("invalid ") + (binary ? "GLB" : "glTF") + ": " + first_line(err));
  }
  Extractor ex(model, source);
  ex.add_scene_or_meshes();
  TriangleSoup soup = ex.take();
  if (soup.triangles.empty())
    fail(source, "no triangle primitives in the " + std::string(model.scenes.empty() ? "file" : "scene") +
                     " (points and lines are not surfaces)");
  return soup;
}

}  // namespace bcs::detail
