// A figure's files: the formats --formats accepts, and the PDF and PNG that librsvg and cairo
// render from an SVG whose drawing is known: the page size in points, the pixels of the PNG
// (decoded again by cairo) where the SVG paints them, and the same bytes from the same SVG.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <memory>
#include <regex>
#include <thread>

#include <cairo.h>

#include "core/error.hpp"
#include "reports/figures/figure_files.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

/// 200 x 100 pixels: white, the left half Okabe-Ito blue (#0072B2).
const std::string kHalfBlue =
    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\" viewBox=\"0 0 200 "
    "100\"><rect width=\"200\" height=\"100\" fill=\"#ffffff\"/><rect width=\"100\" "
    "height=\"100\" fill=\"#0072B2\"/></svg>";

struct PngReader {
  const std::string* bytes;
  std::size_t at = 0;
};

cairo_status_t read_png_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* reader = static_cast<PngReader*>(closure);
  if (reader->at + length > reader->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, reader->bytes->data() + reader->at, length);
  reader->at += length;
  return CAIRO_STATUS_SUCCESS;
}

/// The colour at pixel (x, y) of a PNG, as 0xRRGGBB.
unsigned pixel_at(const std::string& png, int x, int y, int& width, int& height) {
  PngReader reader{&png};
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> image(
      cairo_image_surface_create_from_png_stream(read_png_bytes, &reader), cairo_surface_destroy);
  REQUIRE(cairo_surface_status(image.get()) == CAIRO_STATUS_SUCCESS);
  width = cairo_image_surface_get_width(image.get());
  height = cairo_image_surface_get_height(image.get());
  const unsigned char* row =
      cairo_image_surface_get_data(image.get()) + y * cairo_image_surface_get_stride(image.get());
  std::uint32_t argb = 0;
  std::memcpy(&argb, row + 4 * x, 4);
  return argb & 0xFFFFFFu;
}

}  // namespace

TEST_CASE("figure formats: a comma-separated list, each known once", "[reports][figures]") {
  CHECK(parse_figure_formats("svg,pdf,png", "--formats") ==
        std::vector<FigureFormat>{FigureFormat::kSvg, FigureFormat::kPdf, FigureFormat::kPng});
  CHECK(parse_figure_formats("pdf", "--formats") == std::vector<FigureFormat>{FigureFormat::kPdf});
  const auto refused = [](const std::string& list) {
    try {
      parse_figure_formats(list, "--formats");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(refused("svg,eps") ==
        "--formats: unknown figure format 'eps'; allowed: a "
        "comma-separated list of svg, pdf, png");
  CHECK(refused("") ==
        "--formats: unknown figure format ''; allowed: a comma-separated list "
        "of svg, pdf, png");
  CHECK(refused("png,png") == "--formats: format 'png' is listed twice; allowed: each once");
}

TEST_CASE("a figure's PNG has the SVG's pixels at twice its size", "[reports][figures]") {
  const std::string png = render_figure(kHalfBlue, FigureFormat::kPng);
  REQUIRE(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  int width = 0, height = 0;
  CHECK(pixel_at(png, 50, 100, width, height) == 0x0072B2u);
  CHECK(width == 400);
  CHECK(height == 200);
  CHECK(pixel_at(png, 350, 100, width, height) == 0xFFFFFFu);
  CHECK(render_figure(kHalfBlue, FigureFormat::kPng) == png);
}

TEST_CASE("a figure's PDF is a page of the SVG's size in points, the same bytes each time",
          "[reports][figures]") {
  const std::string pdf = render_figure(kHalfBlue, FigureFormat::kPdf);
  REQUIRE(pdf.compare(0, 5, "%PDF-") == 0);
  // 200 x 100 CSS pixels at 72 / 96 points each.
  CHECK(std::regex_search(pdf, std::regex(R"(/MediaBox \[ ?0 0 150 75 ?\])")));
  // Rendered again more than a second later: no clock in the bytes.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  CHECK(render_figure(kHalfBlue, FigureFormat::kPdf) == pdf);
  CHECK(render_figure(kHalfBlue, FigureFormat::kSvg) == kHalfBlue);
}

TEST_CASE("a figure's files are written in each format asked for", "[reports][figures]") {
  const auto dir = test::scratch_directory("figure-files");
  const auto written =
      write_figure_files(dir, "half", kHalfBlue, {FigureFormat::kPng, FigureFormat::kSvg});
  CHECK(written == std::vector<std::filesystem::path>{dir / "half.png", dir / "half.svg"});
  CHECK(test::file_text(dir / "half.svg") == kHalfBlue);
  CHECK(test::file_text(dir / "half.png") == render_figure(kHalfBlue, FigureFormat::kPng));
  CHECK_FALSE(std::filesystem::exists(dir / "half.pdf"));
}
