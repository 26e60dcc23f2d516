#include "reports/figures/figure_files.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

#include <cairo-pdf.h>
#include <cairo.h>
#include <librsvg/rsvg.h>

#include "core/error.hpp"
#include "core/files/text_file.hpp"

namespace ctrlbench {
namespace {

/// The name table of the formats, declared once: what --formats accepts and each extension.
constexpr std::pair<FigureFormat, const char*> kFormatNames[] = {
    {FigureFormat::kSvg, "svg"}, {FigureFormat::kPdf, "pdf"}, {FigureFormat::kPng, "png"}};

/// PNG pixels per SVG pixel: 1280 pixels across a 640-pixel chart, about 190 dpi at a paper's
/// 6.7-inch text width.
constexpr double kPngScale = 2.0;
/// PDF points per SVG (CSS) pixel: 72 / 96.
constexpr double kPointsPerPixel = 0.75;

struct HandleRelease {
  void operator()(RsvgHandle* handle) const { g_object_unref(handle); }
};
struct SurfaceRelease {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
struct ContextRelease {
  void operator()(cairo_t* context) const { cairo_destroy(context); }
};

/// Takes a GError's message and frees it.
std::string taken_message(GError* error) {
  std::string message = error != nullptr ? error->message : "unknown error";
  if (error != nullptr) g_error_free(error);
  return message;
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::vector<FigureFormat> parse_figure_formats(const std::string& list, const std::string& option) {
  std::string allowed;
  for (const auto& [format, name] : kFormatNames) {
    allowed += (allowed.empty() ? "" : ", ") + std::string(name);
  }
  std::vector<FigureFormat> formats;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    const auto* found = std::find_if(std::begin(kFormatNames), std::end(kFormatNames),
                                     [&](const auto& entry) { return name == entry.second; });
    if (found == std::end(kFormatNames)) {
      throw InputError(
          "", option,
          "unknown figure format '" + name + "'; allowed: a comma-separated list of " + allowed);
    }
    if (std::find(formats.begin(), formats.end(), found->first) != formats.end()) {
      throw InputError("", option, "format '" + name + "' is listed twice; allowed: each once");
    }
    formats.push_back(found->first);
    start = comma + 1;
  }
  return formats;
}

const char* figure_extension(FigureFormat format) {
  for (const auto& [known, name] : kFormatNames) {
    if (known == format) return name;
  }
  throw std::logic_error("a figure format without a name");
}

std::string render_figure(const std::string& svg, FigureFormat format) {
  if (format == FigureFormat::kSvg) return svg;
  GError* error = nullptr;
  const std::unique_ptr<RsvgHandle, HandleRelease> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) throw std::runtime_error("librsvg cannot read a figure: " + taken_message(error));
  gdouble width = 0.0, height = 0.0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width, &height)) {
    throw std::runtime_error("a figure's SVG has no size in pixels");
  }
  std::string bytes;
  double scale = 1.0;
  std::unique_ptr<cairo_surface_t, SurfaceRelease> surface;
  if (format == FigureFormat::kPdf) {
    scale = kPointsPerPixel;
    surface.reset(
        cairo_pdf_surface_create_for_stream(append_bytes, &bytes, width * scale, height * scale));
    // Without a date of its own, cairo stamps the time of the call: the same figure would give
    // other bytes at every run.
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE,
                                   "2000-01-01T00:00:00Z");
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "ctrlbench");
  } else {
    scale = kPngScale;
    surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32,
                                             static_cast<int>(std::ceil(width * scale)),
                                             static_cast<int>(std::ceil(height * scale))));
  }
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo cannot make a surface: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  {
    const std::unique_ptr<cairo_t, ContextRelease> context(cairo_create(surface.get()));
    cairo_scale(context.get(), scale, scale);
    const RsvgRectangle viewport{0.0, 0.0, width, height};
    if (!rsvg_handle_render_document(handle.get(), context.get(), &viewport, &error)) {
      throw std::runtime_error("librsvg cannot draw a figure: " + taken_message(error));
    }
  }
  if (format == FigureFormat::kPng) {
    cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes);
  }
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo cannot write a figure: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  return bytes;
}

std::vector<std::filesystem::path> write_figure_files(const std::filesystem::path& directory,
                                                      const std::string& name,
                                                      const std::string& svg,
                                                      const std::vector<FigureFormat>& formats) {
  std::vector<std::filesystem::path> written;
  for (const FigureFormat format : formats) {
    const auto file = directory / (name + "." + figure_extension(format));
    write_file_atomically(file, render_figure(svg, format));
    written.push_back(file);
  }
  return written;
}

}  // namespace ctrlbench
