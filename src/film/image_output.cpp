// write_image: pick the writer from the extension, check the film, write atomically.
#include "voxray/film/image_output.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "voxray/core/atomic_file.h"
#include "image_writers.h"
#include "ocio_config.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string extension_list() {
    std::string s;
    for (const auto& e : supported_image_extensions()) s += (s.empty() ? "" : ", ") + e;
    return s;
}

// The film's buffers must match its size; a mismatch is a caller bug, caught before any file
// is created.
void check_film(const Film& film) {
    const size_t n = size_t(film.width()) * size_t(film.height());
    if (n == 0) throw Error("the film is empty (0x0)");
    auto check = [&](size_t size, bool wanted, const char* what) {
        if (wanted && size != n)
            throw Error(std::string("film ") + what + " buffer has " + std::to_string(size) +
                        " entries, expected " + std::to_string(n));
    };
    check(film.rgba.size(), true, "colour");
    check(film.depth.size(), film.aovs().depth, "depth");
    check(film.normal.size(), film.aovs().normal, "normal");
    check(film.object_id.size(), film.aovs().object_id, "object id");
}

}  // namespace

const std::vector<std::string>& supported_image_extensions() {
    static const std::vector<std::string> exts = {".png", ".tif", ".tiff", ".jpg", ".jpeg", ".exr"};
    return exts;
}

bool is_supported_image_path(const std::string& path, std::string* why) {
    const std::string ext = lower_extension(path);
    const auto& exts = supported_image_extensions();
    if (std::find(exts.begin(), exts.end(), ext) != exts.end()) return true;
    if (why)
        *why = (ext.empty() ? std::string("no file extension") : "unsupported image type '" + ext + "'") +
               "; use one of " + extension_list();
    return false;
}

std::string partial_path(const std::string& path) {
    std::filesystem::path p(path);
    p.replace_filename(p.stem().string() + ".partial" + p.extension().string());
    return p.string();
}

void write_image(const Film& film, const std::string& path, const OutputOptions& options) {
    std::string why;
    if (!is_supported_image_path(path, &why)) throw Error(path + ": " + why);
    try {
        check_film(film);
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
    const std::string ext = lower_extension(path);
    if (ext == ".exr") {
        write_atomically(path, [&](const std::string& temp) { film_detail::write_exr(film, temp, options); });
        return;
    }
    // Check display, view and the film's colour space in the config before creating anything,
    // so a typo or a config without the working space costs no temp file.
    try {
        check_display_view(options.display, options.view);
        film_detail::input_colourspace(film.space);
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
    const film_detail::DisplayFormat format = ext == ".png"                    ? film_detail::DisplayFormat::png
                                              : (ext == ".jpg" || ext == ".jpeg") ? film_detail::DisplayFormat::jpeg
                                                                                  : film_detail::DisplayFormat::tiff;
    write_atomically(
        path, [&](const std::string& temp) { film_detail::write_display_image(film, temp, options, format); });
}

}  // namespace voxray
