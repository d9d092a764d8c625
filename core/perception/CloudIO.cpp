// PCL stays in this file: clouds cross the boundary as perception::PointCloud.
#include "perception/CloudIO.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>

#include "common/AtomicFile.hpp"
#include "common/DecimalNumber.hpp"
#include "common/InputFile.hpp"
#include "common/PlyHeader.hpp"
#include "perception/detail/PcdHeader.hpp"

namespace weldcell::perception {
namespace {

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

bool hasField(const pcl::PCLPointCloud2& c, const std::string& name) {
  return std::any_of(c.fields.begin(), c.fields.end(), [&](const auto& f) { return f.name == name; });
}

/// A PCL cloud blob laid out as the header says (its data not yet allocated).
pcl::PCLPointCloud2 blobFor(const detail::PcdHeader& h) {
  pcl::PCLPointCloud2 blob;
  blob.width = static_cast<std::uint32_t>(h.width);
  blob.height = static_cast<std::uint32_t>(h.height);
  blob.point_step = static_cast<std::uint32_t>(h.pointBytes);
  blob.row_step = static_cast<std::uint32_t>(h.pointBytes * h.width);
  for (const auto& f : h.fields) {
    pcl::PCLPointField pf;
    pf.name = f.name;
    pf.offset = static_cast<std::uint32_t>(f.offset);
    pf.count = static_cast<std::uint32_t>(f.count);
    if (f.type != 'F' && f.size == 8) continue;  // a 64-bit integer field: skipped (its offset stays counted)
    using T = pcl::PCLPointField::PointFieldTypes;
    if (f.type == 'F') pf.datatype = f.size == 8 ? T::FLOAT64 : T::FLOAT32;
    else if (f.type == 'I') pf.datatype = f.size == 1 ? T::INT8 : f.size == 2 ? T::INT16 : T::INT32;
    else pf.datatype = f.size == 1 ? T::UINT8 : f.size == 2 ? T::UINT16 : T::UINT32;
    blob.fields.push_back(pf);
  }
  blob.is_dense = false;
  return blob;
}

/// Reads an uncompressed binary PCD itself, from the header already checked: PCL 1.13's reader
/// crashed (a segmentation fault inside PCDReader::read) on a binary PCD fuzz_cloud made.
Result<pcl::PCLPointCloud2> readBinaryPcd(const std::filesystem::path& path, const detail::PcdHeader& h) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> data(static_cast<std::size_t>(h.points * h.pointBytes));
  in.seekg(static_cast<std::streamoff>(h.headerBytes));
  if (!in || !in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size())))
    return Error::io(path.string() + ": cannot read the PCD's binary data");
  pcl::PCLPointCloud2 blob = blobFor(h);
  blob.data = std::move(data);
  return blob;
}

/// Stores `v` as a field value of `type` and `size` at `to`.
void storeValue(unsigned char* to, char type, std::uint64_t size, double v) {
  const auto clamped = [&](double lo, double hi) { return std::isfinite(v) ? std::clamp(std::round(v), lo, hi) : 0.0; };
  if (type == 'F' && size == 4) {
    const auto f = static_cast<float>(v);
    std::memcpy(to, &f, 4);
  } else if (type == 'F') {
    std::memcpy(to, &v, 8);
  } else if (size == 8) {
    // a 64-bit integer field: not used (blobFor leaves it out)
  } else if (type == 'I') {
    const double lo = -std::ldexp(1.0, static_cast<int>(8 * size - 1)), hi = -lo - 1.0;
    const auto i = static_cast<std::int32_t>(clamped(lo, hi));
    std::memcpy(to, &i, size);  // little-endian: the low bytes
  } else {
    const auto u = static_cast<std::uint32_t>(clamped(0.0, std::ldexp(1.0, static_cast<int>(8 * size)) - 1.0));
    std::memcpy(to, &u, size);
  }
}

/// Reads an ASCII PCD itself, from the header already checked: PCL 1.13's reader used freed
/// memory on an ASCII PCD fuzz_cloud made (a heap-use-after-free inside PCDReader::read).
Result<pcl::PCLPointCloud2> readAsciiPcd(const std::filesystem::path& path, const detail::PcdHeader& h) {
  auto body = readFileFrom(path, h.headerBytes);
  if (!body) return body.error();
  const std::string& text = *body;
  pcl::PCLPointCloud2 blob = blobFor(h);
  blob.data.assign(static_cast<std::size_t>(h.points * h.pointBytes), 0);
  std::size_t at = 0;
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  for (std::uint64_t i = 0; i < h.points; ++i) {
    unsigned char* point = blob.data.data() + i * h.pointBytes;
    for (const auto& f : h.fields)
      for (std::uint64_t k = 0; k < f.count; ++k) {
        while (at < text.size() && isSpace(text[at])) ++at;
        const std::size_t begin = at;
        while (at < text.size() && !isSpace(text[at])) ++at;
        if (begin == at)
          return Error::parse(path.string() + ": truncated PCD: the ASCII data ends in point " + std::to_string(i + 1) +
                              " of " + std::to_string(h.points));
        double v = 0.0;
        if (!parseDecimal(std::string_view(text).substr(begin, at - begin), v) || (f.type != 'F' && !std::isfinite(v)))
          return Error::parse(path.string() + ": malformed PCD: point " + std::to_string(i + 1) + " has '" +
                              text.substr(begin, std::min<std::size_t>(at - begin, 20)) + "' for field '" + f.name +
                              "', not a number");
        unsigned char* to = point + f.offset + k * f.size;
        if (f.type == 'F' && f.size == 4 && (f.name == "rgb" || f.name == "rgba") &&
            text.find_first_not_of("0123456789", begin) >= at) {
          // PCL writes a float rgb field as the uint32 of its bits (opaque colours are NaNs as floats)
          const auto packed = static_cast<std::uint32_t>(std::clamp(v, 0.0, 4294967295.0));
          std::memcpy(to, &packed, 4);
        } else {
          storeValue(to, f.type, f.size, v);
        }
      }
  }
  return blob;
}

/// Checks the file before PCL sees it: PCL 1.13 crashes on empty PCDs and trusts header sizes.
/// Returns the checked PCD header (nothing for a PLY).
Result<std::optional<detail::PcdHeader>> checkCloudFile(const std::filesystem::path& path, const std::string& ext,
                                                        const CloudLoadLimits& limits) {
  auto bytes = checkInputFile(path, "point cloud", limits.maxFileBytes);
  if (!bytes) return bytes.error();
  auto head = readFileHead(path, 64u << 10);
  if (!head) return head.error();
  if (ext == ".ply") {
    auto ply = parsePlyHeader(*head, *bytes, limits.maxPoints, path.string());
    if (!ply) return ply.error();
    if (ply->count("vertex") == 0) return Error::parse(path.string() + ": the file holds no points (element vertex 0)");
    // PCL 1.13's PLY reader aborts on a failed assert for a list property of the vertices (fuzz_cloud)
    for (const auto& p : ply->element("vertex")->properties)
      if (p.isList())
        return Error::parse(path.string() + ": PLY vertices have a list property '" + p.name +
                            "' (the points of a cloud hold numbers, not lists)");
    return std::optional<detail::PcdHeader>{};
  }
  const std::string& h = *head;
  const bool pcdLike = h.find("FIELDS") != std::string::npos || h.find("VERSION") != std::string::npos || h.rfind("#", 0) == 0;
  if (!pcdLike) return Error::parse(path.string() + ": not a PCD file (no PCD header)");
  auto pcd = detail::parsePcdHeader(*head, *bytes, limits.maxPoints, path.string());
  if (!pcd) return pcd.error();
  return std::optional<detail::PcdHeader>(std::move(*pcd));
}

}  // namespace

Result<PointCloud> loadCloud(const std::filesystem::path& path, const std::string& frame, const CloudLoadLimits& limits) {
  const std::string ext = lowerExtension(path);
  if (ext != ".pcd" && ext != ".ply")
    return Error::unsupported(path.string() + ": unsupported cloud extension '" + ext + "' (use .pcd or .ply)");
  auto checked = checkCloudFile(path, ext, limits);
  if (!checked) return checked.error();
  const std::optional<detail::PcdHeader>& pcd = *checked;

  pcl::PCLPointCloud2 blob;
  int rc = -1;
  try {
    if (pcd) {
      if (pcd->data == detail::PcdHeader::Data::Binary) {
        auto read = readBinaryPcd(path, *pcd);
        if (!read) return read.error();
        blob = std::move(*read);
        rc = 0;
      } else if (pcd->data == detail::PcdHeader::Data::Ascii) {
        auto read = readAsciiPcd(path, *pcd);
        if (!read) return read.error();
        blob = std::move(*read);
        rc = 0;
      } else {
        pcl::PCDReader reader;  // binary_compressed (LZF)
        rc = reader.read(path.string(), blob);
      }
    } else {
      pcl::PLYReader reader;
      rc = reader.read(path.string(), blob);
    }
  } catch (const std::exception& e) {
    return Error::parse(path.string() + ": unreadable cloud: " + e.what());
  } catch (...) {
    return Error::parse(path.string() + ": unreadable cloud: the reader failed");
  }
  if (rc < 0) return Error::parse(path.string() + ": PCL could not read the cloud (malformed header or data)");
  if (!hasField(blob, "x") || !hasField(blob, "y") || !hasField(blob, "z"))
    return Error::parse(path.string() + ": the cloud has no x, y, z fields");
  const std::size_t count = static_cast<std::size_t>(blob.width) * blob.height;
  if (count == 0) return Error::parse(path.string() + ": the file holds no points");
  if (count > limits.maxPoints || blob.data.size() < count * static_cast<std::size_t>(blob.point_step))
    return Error::parse(path.string() + ": the cloud's data is shorter than its " + std::to_string(count) + " points");

  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(blob, xyz);
  const bool normals = hasField(blob, "normal_x") && hasField(blob, "normal_y") && hasField(blob, "normal_z");
  const bool colors = hasField(blob, "rgb") || hasField(blob, "rgba");
  pcl::PointCloud<pcl::Normal> nrm;
  pcl::PointCloud<pcl::PointXYZRGB> rgb;
  if (normals) pcl::fromPCLPointCloud2(blob, nrm);
  if (colors) pcl::fromPCLPointCloud2(blob, rgb);

  PointCloud out;
  out.frame = frame;
  if (blob.height > 1) {
    out.sourceWidth = blob.width;
    out.sourceHeight = blob.height;
  }
  out.points.reserve(xyz.size());
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const auto& p = xyz[i];
    if (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z)) continue;  // organized clouds mark holes with NaN
    const float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    if (!std::isfinite(m)) return Error::parse(path.string() + ": point " + std::to_string(i) + " has an infinite coordinate");
    if (m > kAbsurdMagnitude)
      return Error::invalid(path.string() + ": point " + std::to_string(i) + " lies " + std::to_string(m) +
                            " from the origin: absurd magnitude (limit 1e6)");
    out.points.emplace_back(p.x, p.y, p.z);
    if (normals) {
      Eigen::Vector3f n(nrm[i].normal_x, nrm[i].normal_y, nrm[i].normal_z);
      out.normals.push_back(n.allFinite() && n.norm() > 0 ? n.normalized() : Eigen::Vector3f::Zero());
    }
    if (colors) out.colors.push_back({rgb[i].r, rgb[i].g, rgb[i].b});
  }
  if (out.points.empty())
    return Error::parse(path.string() + ": all " + std::to_string(count) + " points are NaN (no valid point)");
  return out;
}

Status saveCloud(const std::filesystem::path& path, const PointCloud& cloud, PcdEncoding encoding) {
  const std::string ext = lowerExtension(path);
  if (ext != ".pcd" && ext != ".ply")
    return Error::unsupported(path.string() + ": unsupported cloud extension '" + ext + "' (use .pcd or .ply)");
  if (cloud.empty()) return Error::invalid(path.string() + ": refusing to write an empty cloud");
  pcl::PCLPointCloud2 blob;
  if (cloud.hasNormals()) {
    pcl::PointCloud<pcl::PointNormal> c;
    c.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      c[i].getVector3fMap() = cloud.points[i];
      c[i].getNormalVector3fMap() = cloud.normals[i];
      c[i].curvature = 0.0f;
    }
    pcl::toPCLPointCloud2(c, blob);
  } else if (cloud.hasColors()) {
    pcl::PointCloud<pcl::PointXYZRGB> c;
    c.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      c[i].getVector3fMap() = cloud.points[i];
      c[i].r = cloud.colors[i][0];
      c[i].g = cloud.colors[i][1];
      c[i].b = cloud.colors[i][2];
    }
    pcl::toPCLPointCloud2(c, blob);
  } else {
    pcl::PointCloud<pcl::PointXYZ> c;
    c.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) c[i].getVector3fMap() = cloud.points[i];
    pcl::toPCLPointCloud2(c, blob);
  }
  const std::filesystem::path tmp = temporaryPathFor(path);  // PCL opens the file itself
  int rc = -1;
  try {
    if (ext == ".ply") {
      pcl::PLYWriter w;
      rc = w.writeBinary(tmp.string(), blob);
    } else {
      pcl::PCDWriter w;
      switch (encoding) {
        case PcdEncoding::Ascii: rc = w.writeASCII(tmp.string(), blob); break;
        case PcdEncoding::Binary: rc = w.writeBinary(tmp.string(), blob); break;
        case PcdEncoding::BinaryCompressed: rc = w.writeBinaryCompressed(tmp.string(), blob); break;
      }
    }
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return Error::io(path.string() + ": cannot write: " + e.what());
  }
  if (rc < 0) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return Error::io(path.string() + ": cannot write the cloud (is the folder writable?)");
  }
  return commitTemporaryFile(tmp, path);  // fsync, rename over path, fsync the folder
}

}  // namespace weldcell::perception
