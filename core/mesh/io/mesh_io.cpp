// Reading: file or memory buffer -> the parser of its format -> optional welding.
#include "core/mesh/io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string_view>

#include "core/mesh/io/mesh_readers.h"
#include "core/mesh/repair/weld.h"

namespace bcs {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void require_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) detail::fail(path, "no such file");
  if (std::filesystem::is_directory(status)) detail::fail(path, "is a directory, not a mesh file");
}

std::vector<std::uint8_t> read_whole_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) detail::fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::vector<std::uint8_t> bytes;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && std::filesystem::is_regular_file(status)) bytes.reserve(size);
  std::uint8_t buf[1 << 16];
  for (std::size_t got; (got = std::fread(buf, 1, sizeof buf, f.get())) > 0;)
    bytes.insert(bytes.end(), buf, buf + got);
  if (std::ferror(f.get())) detail::fail(path, std::string("read error: ") + std::strerror(errno));
  return bytes;
}

TriangleSoup parse(std::span<const std::uint8_t> bytes, MeshFormat format, const std::string& source,
                   const std::string& base_dir, const LoadOptions& options) {
  if (bytes.empty()) detail::fail(source, "file is empty");
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  TriangleSoup soup;
  switch (format) {
    case MeshFormat::obj: soup = detail::parse_obj(text, source); break;
    case MeshFormat::off: soup = detail::parse_off(text, source); break;
    case MeshFormat::ply: soup = detail::parse_ply(bytes, source); break;
    case MeshFormat::gltf: soup = detail::parse_gltf(bytes, false, source, base_dir); break;
    case MeshFormat::glb: soup = detail::parse_gltf(bytes, true, source, base_dir); break;
  }
  const bool gltf = format == MeshFormat::gltf || format == MeshFormat::glb;
  if (options.weld || (gltf && !options.keep_gltf_seams))
    soup = weld_vertices(soup, options.weld_tolerance).mesh;
  return soup;
}

}  // namespace

MeshFormat mesh_format_from_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".off") return MeshFormat::off;
  if (ext == ".ply") return MeshFormat::ply;
  if (ext == ".gltf") return MeshFormat::gltf;
  if (ext == ".glb") return MeshFormat::glb;
  detail::fail(path, "unknown mesh format '" + (ext.empty() ? std::string("(no extension)") : ext) +
                         "': use .obj, .off, .ply, .gltf or .glb");
}

TriangleSoup read_mesh(const std::string& path, const LoadOptions& options) {
  require_file(path);
  const MeshFormat format = mesh_format_from_path(path);
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  std::string base_dir = std::filesystem::path(path).parent_path().string();
  if (base_dir.empty()) base_dir = ".";
  TriangleSoup soup = parse(bytes, format, path, base_dir, options);
  soup.name = std::filesystem::path(path).stem().string();
  return soup;
}

TriangleSoup read_mesh_from_memory(std::span<const std::uint8_t> bytes, MeshFormat format,
                                   const std::string& name, const LoadOptions& options) {
  TriangleSoup soup = parse(bytes, format, name, /*base_dir=*/"", options);
  soup.name = std::filesystem::path(name).stem().string();
  return soup;
}

}  // namespace bcs
