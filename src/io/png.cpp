#include "io/png.h"

#include <png.h>

#include <cstdio>
#include <stdexcept>

#include "io/atomic_file.h"

namespace filosim {

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  AtomicFile file(path);
  FILE* fp = std::fopen(file.temp_path().c_str(), "wb");
  if (fp == nullptr) throw std::runtime_error("cannot create " + file.temp_path().string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    throw std::runtime_error("libpng failed writing " + path.string());
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0) throw std::runtime_error("error while writing " + path.string());
  file.commit();
}

}  // namespace filosim
