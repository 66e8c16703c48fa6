#include "runtime/cloud_io/depth_image.h"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

// 2^26 pixels (8192 x 8192, 128 MiB of samples): beyond any depth sensor, and
// a bound on what a small file can make the reader allocate.
constexpr std::uint64_t kMaxDepthPixels = std::uint64_t{1} << 26;

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError(path.string() + ": " + what);
}

// libpng reports through these: the message is kept, then longjmp back.
struct PngErrors {
  char message[256] = "corrupt PNG data";
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Decodes into `image`; returns false with errors->message set on a libpng
// error. No object with a destructor lives across the setjmp.
bool DecodePng(std::FILE* f, DepthImage* image, PngErrors* errors, std::string* format_error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, errors, OnPngError, OnPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  std::vector<png_bytep>* rows = new std::vector<png_bytep>();
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    delete rows;
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int depth = png_get_bit_depth(png, info);
  const int colour = png_get_color_type(png, info);
  if (depth != 16 || colour != PNG_COLOR_TYPE_GRAY) {
    *format_error = "a depth image is a 16-bit grey PNG; this one has " + std::to_string(depth) +
                    "-bit samples and colour type " + std::to_string(colour) +
                    (colour == PNG_COLOR_TYPE_GRAY ? " (grey)" : " (not grey)");
    png_destroy_read_struct(&png, &info, nullptr);
    delete rows;
    return true;
  }
  if (width > 100000 || height > 100000 || std::uint64_t{width} * height > kMaxDepthPixels) {
    *format_error = "image of " + std::to_string(width) + " x " + std::to_string(height) +
                    " pixels is larger than any depth sensor's (at most " +
                    std::to_string(kMaxDepthPixels) + " pixels)";
    png_destroy_read_struct(&png, &info, nullptr);
    delete rows;
    return true;
  }
  png_set_swap(png);  // PNG stores 16-bit samples big-endian
  png_read_update_info(png, info);
  image->width = static_cast<int>(width);
  image->height = static_cast<int>(height);
  image->depth.assign(static_cast<std::size_t>(width) * height, 0);
  rows->resize(height);
  for (png_uint_32 r = 0; r < height; ++r)
    (*rows)[r] = reinterpret_cast<png_bytep>(image->depth.data() + std::size_t{r} * width);
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  delete rows;
  return true;
}

bool EncodePng(std::FILE* f, const DepthImage& image, PngErrors* errors) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, errors, OnPngError, OnPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  std::vector<png_bytep>* rows = new std::vector<png_bytep>(image.height);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    delete rows;
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_swap(png);
  for (int r = 0; r < image.height; ++r) {
    (*rows)[r] = reinterpret_cast<png_bytep>(
        const_cast<std::uint16_t*>(image.depth.data() + std::size_t(r) * image.width));
  }
  png_write_image(png, rows->data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  delete rows;
  return true;
}

}  // namespace

DepthIntrinsics ReadDepthIntrinsics(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "cannot open the intrinsics file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    Fail(path, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) Fail(path, "expected a JSON object with fx, fy, cx, cy, width, height");
  DepthIntrinsics k;
  const auto number = [&](const char* key, bool required, double fallback) {
    if (!j.contains(key)) {
      if (required) Fail(path, std::string(key) + ": missing field");
      return fallback;
    }
    if (!j[key].is_number()) Fail(path, std::string(key) + ": expected a number");
    const double v = j[key].get<double>();
    if (!std::isfinite(v) || v <= 0) Fail(path, std::string(key) + ": must be finite and > 0");
    return v;
  };
  for (const auto& [key, value] : j.items()) {
    if (key != "fx" && key != "fy" && key != "cx" && key != "cy" && key != "width" &&
        key != "height" && key != "depth_scale")
      Fail(path, key + ": unknown field (expected fx, fy, cx, cy, width, height, depth_scale)");
  }
  k.fx = number("fx", true, 0);
  k.fy = number("fy", true, 0);
  k.cx = number("cx", true, 0);
  k.cy = number("cy", true, 0);
  const double width = number("width", true, 0), height = number("height", true, 0);
  if (width != std::floor(width) || height != std::floor(height) || width > 100000 ||
      height > 100000)
    Fail(path, "width and height must be whole numbers of pixels up to 100000");
  k.width = static_cast<int>(width);
  k.height = static_cast<int>(height);
  k.depth_scale = number("depth_scale", false, 0.001);
  return k;
}

DepthImage ReadDepthPng(const std::filesystem::path& path) {
  const File f(std::fopen(path.c_str(), "rb"));
  if (!f) Fail(path, "cannot open the depth image");
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, f.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    Fail(path, "not a PNG file (a depth image is a 16-bit grey PNG)");
  std::rewind(f.get());
  DepthImage image;
  PngErrors errors;
  std::string format_error;
  if (!DecodePng(f.get(), &image, &errors, &format_error))
    Fail(path, std::string("corrupt PNG: ") + errors.message);
  if (!format_error.empty()) Fail(path, format_error);
  return image;
}

PointCloud DepthImageToCloud(const DepthImage& image, const DepthIntrinsics& k,
                             const std::string& image_name) {
  if (image.width != k.width || image.height != k.height) {
    throw InputError(image_name + ": image of " + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + " pixels, the intrinsics say " +
                     std::to_string(k.width) + " x " + std::to_string(k.height));
  }
  PointCloud cloud;
  cloud.width = image.width;
  cloud.height = image.height;
  cloud.points.setConstant(3, static_cast<Eigen::Index>(image.depth.size()),
                           std::numeric_limits<float>::quiet_NaN());
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * image.width + u;
      if (image.depth[i] == 0) continue;
      const double z = image.depth[i] * k.depth_scale;
      cloud.points.col(static_cast<Eigen::Index>(i)) =
          Eigen::Vector3d((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z).cast<float>();
    }
  }
  return cloud;
}

void WriteDepthPng(const std::filesystem::path& path, const DepthImage& image) {
  KG_CHECK_ARG(image.width > 0 && image.height > 0 &&
                   image.depth.size() == static_cast<std::size_t>(image.width) * image.height,
               "WriteDepthPng: ", image.depth.size(), " samples for ", image.width, " x ",
               image.height, " pixels");
  WriteAtomically(path, [&](const std::filesystem::path& tmp) {
    const File f(std::fopen(tmp.c_str(), "wb"));
    if (!f) Fail(path, "cannot create the file");
    PngErrors errors;
    if (!EncodePng(f.get(), image, &errors))
      Fail(path, std::string("PNG encoding failed: ") + errors.message);
    if (std::fflush(f.get()) != 0) Fail(path, "write failed");
  });
}

}  // namespace kg
