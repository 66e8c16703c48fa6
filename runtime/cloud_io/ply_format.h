#pragma once
// The PLY format (Stanford polygon file), read and written without PCL.
// Internal to runtime/cloud_io: point_cloud_file.h is the API.
//
// Reads format ascii 1.0, binary_little_endian 1.0 and binary_big_endian 1.0.
// The points are the vertex element's x, y, z (float or double), with normals
// when it has all of nx, ny, nz (or normal_x, normal_y, normal_z); every
// other property, element and list (faces, colours, texture coordinates) is
// skipped by its declared types. Organised clouds follow PCL's conventions:
// obj_info num_cols / num_rows give width x height, and a range_grid element
// (one list of vertex indices per pixel, empty for a missing return) places
// the stored vertices in the grid, the missing points and their normals NaN;
// or, as PCL's writer does by default, the first camera element's viewportx x
// viewporty (integers) lays out all the vertices. Without a range_grid, the
// size given must equal the vertex count. Bytes after the binary data are
// ignored; ASCII lines after the last element are an error.

#include <string>
#include <string_view>

#include "runtime/geometry/point_cloud.h"

namespace kg {

enum class PlyEncoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

// Decodes a whole PLY file: points in the file's units, normals when the
// file has them. Throws kg::InputError starting with "<name>: " (and the line
// number where one applies) for any malformed or unsupported input, an empty
// cloud or a header that claims more data than the file holds (checked
// before anything is allocated).
PointCloud DecodePly(std::string_view bytes, const std::string& name);

// Encodes `cloud` (points times `scale`, normals as they are) as a vertex
// element of float x y z [nx ny nz]. An organised cloud stores its valid
// points only, with obj_info num_cols / num_rows and a range_grid element.
std::string EncodePly(const PointCloud& cloud, float scale, PlyEncoding encoding);

}  // namespace kg
