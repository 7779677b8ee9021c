// Finding DICOM files and grouping them into series: a folder (searched recursively, files
// recognised by "DICM" at byte 128 -- never by name), a DICOMDIR (its IMAGE records'
// ReferencedFileID), or one file. Series are keyed by SeriesInstanceUID and listed in a stable
// order; the default choice is the CT series with the most slices (a CT exam often carries a
// scout and dose report besides the volume).
#include <algorithm>
#include <filesystem>
#include <map>

#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>

#include "dicom_internal.h"

namespace voxray::io {
namespace {

namespace fs = std::filesystem;

// The files a DICOMDIR's IMAGE directory records point at, relative to its folder.
std::vector<std::string> dicomdir_files(const std::string& path) {
    check_dicom_structure(path);
    gdcm::Reader reader;
    reader.SetFileName(path.c_str());
    bool ok = false;
    try {
        ok = reader.Read();
    } catch (const std::exception&) {
    }
    if (!ok) throw Error(path + ": not a readable DICOMDIR (GDCM could not parse it)");
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    const gdcm::Tag records(0x0004, 0x1220), type(0x0004, 0x1430), file_id(0x0004, 0x1500);
    if (!ds.FindDataElement(records))
        throw Error(path + ": DICOMDIR without DirectoryRecordSequence (0004,1220)");
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(records).GetValueAsSQ();
    std::vector<std::string> out;
    const fs::path folder = fs::path(path).parent_path();
    for (size_t i = 1; sq && i <= sq->GetNumberOfItems(); ++i) {
        const gdcm::DataSet& item = sq->GetItem(i).GetNestedDataSet();
        if (!item.FindDataElement(file_id) || !item.FindDataElement(type)) continue;
        const gdcm::ByteValue* t = item.GetDataElement(type).GetByteValue();
        const gdcm::ByteValue* f = item.GetDataElement(file_id).GetByteValue();
        if (!t || !f || std::string(t->GetPointer(), t->GetLength()).rfind("IMAGE", 0) != 0) continue;
        std::string id(f->GetPointer(), f->GetLength());
        while (!id.empty() && (id.back() == ' ' || id.back() == '\0')) id.pop_back();
        fs::path p = folder;
        size_t start = 0;
        while (start <= id.size()) {  // components are separated by '\'
            size_t end = id.find('\\', start);
            if (end == std::string::npos) end = id.size();
            if (end > start) p /= id.substr(start, end - start);
            start = end + 1;
        }
        out.push_back(p.string());
    }
    if (out.empty()) throw Error(path + ": the DICOMDIR lists no IMAGE records");
    return out;
}

}  // namespace

bool is_dicomdir_name(const std::string& path) {
    std::string n = fs::path(path).filename().string();
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    return n == "DICOMDIR";
}

std::vector<std::string> dicom_files_of(const std::string& path) {
    std::error_code ec;
    if (!fs::is_directory(path, ec)) {
        if (is_dicomdir_name(path)) return dicomdir_files(path);
        return {path};
    }
    if (fs::exists(fs::path(path) / "DICOMDIR", ec)) return dicomdir_files((fs::path(path) / "DICOMDIR").string());
    std::vector<std::string> out;
    for (auto it = fs::recursive_directory_iterator(path, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec) && !is_dicomdir_name(it->path().string()) && has_dicm_magic(it->path().string()))
            out.push_back(it->path().string());
    }
    std::sort(out.begin(), out.end());  // a stable order; geometry decides the slice order
    if (out.empty()) throw Error(path + ": no DICOM files (none with \"DICM\" at byte 128) in this folder");
    return out;
}

std::vector<DicomSeries> scan_dicom_series(const std::string& path) {
    std::map<std::string, DicomSeries> by_uid;
    for (const std::string& file : dicom_files_of(path)) {
        DicomFileHeader h = read_dicom_header(file);
        DicomSeries& s = by_uid[h.series_uid];
        if (s.headers.empty()) {
            s.info.uid = h.series_uid;
            s.info.description = h.description;
            s.info.modality = h.modality;
            s.info.rows = h.frames.front().rows;
            s.info.columns = h.frames.front().columns;
        }
        s.info.slices += int(h.frames.size());
        s.info.files.push_back(file);
        s.headers.push_back(std::move(h));
    }
    std::vector<DicomSeries> out;
    for (auto& [uid, s] : by_uid) out.push_back(std::move(s));
    std::stable_sort(out.begin(), out.end(), [](const DicomSeries& a, const DicomSeries& b) {
        return a.info.modality < b.info.modality;
    });
    for (size_t i = 0; i < out.size(); ++i) out[i].info.number = int(i) + 1;
    return out;
}

}  // namespace voxray::io

namespace voxray {

std::vector<DicomSeriesInfo> list_dicom_series(const std::string& path) {
    std::vector<DicomSeriesInfo> out;
    for (io::DicomSeries& s : io::scan_dicom_series(path)) out.push_back(std::move(s.info));
    return out;
}

const DicomSeriesInfo& choose_dicom_series(const std::vector<DicomSeriesInfo>& series, const std::string& selector,
                                           const std::string& path) {
    if (series.empty()) throw Error(path + ": no DICOM series");
    if (selector.empty()) {
        const DicomSeriesInfo* best = nullptr;
        for (const DicomSeriesInfo& s : series) {
            auto key = [](const DicomSeriesInfo& x) { return std::make_pair(x.modality == "CT", x.slices); };
            if (!best || key(s) > key(*best)) best = &s;
        }
        return *best;
    }
    for (const DicomSeriesInfo& s : series)
        if (s.uid == selector) return s;
    if (selector.find_first_not_of("0123456789") == std::string::npos && selector.size() < 9) {
        const int n = std::stoi(selector);
        if (n >= 1 && n <= int(series.size())) return series[size_t(n) - 1];
    }
    std::string known;
    for (const DicomSeriesInfo& s : series)
        known += "\n  " + std::to_string(s.number) + ": " + s.uid + " " + s.modality + " '" + s.description + "' (" +
                 std::to_string(s.slices) + " slices)";
    throw Error(path + ": no series '" + selector + "' (give a SeriesInstanceUID or a number from 1 to " +
                std::to_string(series.size()) + "):" + known);
}

bool is_dicom_path(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(path, ec)) return io::has_dicm_magic(path) || io::is_dicomdir_name(path);
    if (fs::exists(fs::path(path) / "DICOMDIR", ec)) return true;
    // A folder is DICOM when a file in it (or below, within the first few hundred) says so.
    int seen = 0;
    for (auto it = fs::recursive_directory_iterator(path, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator() && seen < 500; it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        ++seen;
        if (io::has_dicm_magic(it->path().string())) return true;
    }
    return false;
}

}  // namespace voxray
