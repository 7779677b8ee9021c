// One DICOM file's header, read by GDCM up to the pixel data: the tags voxray needs for grouping,
// geometry and values, each missing required tag named as (gggg,eeee) with the file. Enhanced
// multi-frame objects (CT/MR Image Storage with functional groups) give one DicomFrame per frame
// from PerFrameFunctionalGroupsSequence, falling back to SharedFunctionalGroupsSequence.
// Values are read from the element bytes here rather than through gdcm::Attribute, whose
// length assertions would abort on a malformed file instead of letting us report it.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <set>

#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTrace.h>

#include "dicom_internal.h"

namespace voxray::io {
namespace {

struct TagName {
    uint16_t group, element;
    const char* name;
};

std::string tag_text(const TagName& t) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "(%04X,%04X)", t.group, t.element);
    return std::string(t.name) + " " + buf;
}

constexpr TagName kRows{0x0028, 0x0010, "Rows"}, kColumns{0x0028, 0x0011, "Columns"},
    kBitsAllocated{0x0028, 0x0100, "BitsAllocated"}, kBitsStored{0x0028, 0x0101, "BitsStored"},
    kHighBit{0x0028, 0x0102, "HighBit"}, kPixelRepresentation{0x0028, 0x0103, "PixelRepresentation"},
    kSamples{0x0028, 0x0002, "SamplesPerPixel"}, kPhotometric{0x0028, 0x0004, "PhotometricInterpretation"},
    kPosition{0x0020, 0x0032, "ImagePositionPatient"}, kOrientation{0x0020, 0x0037, "ImageOrientationPatient"},
    kPixelSpacing{0x0028, 0x0030, "PixelSpacing"}, kThickness{0x0018, 0x0050, "SliceThickness"},
    kBetween{0x0018, 0x0088, "SpacingBetweenSlices"}, kIntercept{0x0028, 0x1052, "RescaleIntercept"},
    kSlope{0x0028, 0x1053, "RescaleSlope"}, kFrames{0x0028, 0x0008, "NumberOfFrames"},
    kSeriesUid{0x0020, 0x000E, "SeriesInstanceUID"}, kDescription{0x0008, 0x103E, "SeriesDescription"},
    kModality{0x0008, 0x0060, "Modality"}, kPerFrame{0x5200, 0x9230, "PerFrameFunctionalGroupsSequence"},
    kShared{0x5200, 0x9229, "SharedFunctionalGroupsSequence"}, kPlanePosition{0x0020, 0x9113, "PlanePositionSequence"},
    kPlaneOrientation{0x0020, 0x9116, "PlaneOrientationSequence"},
    kPixelMeasures{0x0028, 0x9110, "PixelMeasuresSequence"},
    kValueTransform{0x0028, 0x9145, "PixelValueTransformationSequence"}, kPixelData{0x7FE0, 0x0010, "PixelData"};

gdcm::Tag tag(const TagName& t) { return gdcm::Tag(t.group, t.element); }

const gdcm::DataElement* find(const gdcm::DataSet& ds, const TagName& t) {
    if (!ds.FindDataElement(tag(t))) return nullptr;
    const gdcm::DataElement& de = ds.GetDataElement(tag(t));
    return de.IsEmpty() ? nullptr : &de;
}

std::optional<std::string> text(const gdcm::DataSet& ds, const TagName& t) {
    const gdcm::DataElement* de = find(ds, t);
    if (!de || !de->GetByteValue()) return std::nullopt;
    const gdcm::ByteValue* bv = de->GetByteValue();
    std::string s(bv->GetPointer(), bv->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    size_t a = s.find_first_not_of(' ');
    return a == std::string::npos ? std::string() : s.substr(a);
}

class HeaderParser {
public:
    explicit HeaderParser(std::string file) : m_file(std::move(file)) {}

    [[noreturn]] void fail(const std::string& what) const { throw Error(m_file + ": " + what); }

    std::vector<double> numbers(const gdcm::DataSet& ds, const TagName& t) const {
        std::vector<double> out;
        auto s = text(ds, t);
        if (!s) return out;
        size_t start = 0;
        while (start <= s->size()) {
            size_t end = s->find('\\', start);
            if (end == std::string::npos) end = s->size();
            std::string item = s->substr(start, end - start);
            char* stop = nullptr;
            double v = std::strtod(item.c_str(), &stop);
            while (stop && *stop == ' ') ++stop;
            if (item.empty() || !stop || *stop != '\0' || !std::isfinite(v))
                fail(tag_text(t) + " holds '" + s->substr(0, 80) + "', not a list of numbers");
            out.push_back(v);
            start = end + 1;
        }
        return out;
    }
    std::vector<double> need_numbers(const gdcm::DataSet& ds, const TagName& t, size_t n) const {
        std::vector<double> v = numbers(ds, t);
        if (v.empty()) fail("required tag " + tag_text(t) + " is missing");
        if (v.size() != n)
            fail(tag_text(t) + " has " + std::to_string(v.size()) + " values, needs " + std::to_string(n));
        return v;
    }
    // An unsigned short (US) element, little endian (the retired big-endian syntax is refused).
    int need_us(const gdcm::DataSet& ds, const TagName& t) const {
        const gdcm::DataElement* de = find(ds, t);
        if (!de || !de->GetByteValue()) fail("required tag " + tag_text(t) + " is missing");
        const gdcm::ByteValue* bv = de->GetByteValue();
        if (bv->GetLength() != 2) fail(tag_text(t) + " has " + std::to_string(bv->GetLength()) + " bytes, not 2");
        const auto* p = reinterpret_cast<const unsigned char*>(bv->GetPointer());
        return int(p[0]) | (int(p[1]) << 8);
    }

    // Position, orientation, spacing and rescale of one frame from `ds` (the root data set, or a
    // functional group item); absent values stay as in `f`.
    void frame_geometry(const gdcm::DataSet& ds, DicomFrame& f) const {
        if (auto p = numbers(ds, kPosition); !p.empty()) {
            if (p.size() != 3) fail(tag_text(kPosition) + " has " + std::to_string(p.size()) + " values, needs 3");
            f.position = Vec3d(p[0], p[1], p[2]);
            m_have_position = true;
        }
        if (auto o = numbers(ds, kOrientation); !o.empty()) {
            if (o.size() != 6) fail(tag_text(kOrientation) + " has " + std::to_string(o.size()) + " values, needs 6");
            Vec3d r(o[0], o[1], o[2]), c(o[3], o[4], o[5]);
            if (glm::length(r) < 1e-6 || glm::length(c) < 1e-6 ||
                glm::length(glm::cross(glm::normalize(r), glm::normalize(c))) < 0.9)
                fail(tag_text(kOrientation) + " does not hold two perpendicular unit vectors");
            f.row_dir = glm::normalize(r), f.col_dir = glm::normalize(c);
            m_have_orientation = true;
        }
        if (auto s = numbers(ds, kPixelSpacing); !s.empty()) {
            if (s.size() != 2 || !(s[0] > 0) || !(s[1] > 0))
                fail(tag_text(kPixelSpacing) + " must hold two positive numbers");
            f.row_spacing = s[0], f.col_spacing = s[1];
            m_have_spacing = true;
        }
        if (auto t = numbers(ds, kThickness); t.size() == 1 && t[0] > 0) f.slice_thickness = t[0];
        if (auto v = numbers(ds, kSlope); !v.empty()) {
            if (v.size() != 1 || v[0] == 0) fail(tag_text(kSlope) + " must be one non-zero number");
            f.slope = v[0];
        }
        if (auto v = numbers(ds, kIntercept); !v.empty()) {
            if (v.size() != 1) fail(tag_text(kIntercept) + " must be one number");
            f.intercept = v[0];
        }
    }

    // The first item of sequence `t` in `ds`, or null.
    static const gdcm::DataSet* item(const gdcm::DataSet& ds, const TagName& t, size_t index = 1) {
        const gdcm::DataElement* de = find(ds, t);
        if (!de) return nullptr;
        gdcm::SmartPointer<gdcm::SequenceOfItems> sq = de->GetValueAsSQ();
        if (!sq || sq->GetNumberOfItems() < index) return nullptr;
        return &sq->GetItem(index).GetNestedDataSet();
    }

    // A functional group item: its macros' values go into `f`.
    void functional_group(const gdcm::DataSet* group, DicomFrame& f) const {
        if (!group) return;
        for (const TagName* seq : {&kPlanePosition, &kPlaneOrientation, &kPixelMeasures, &kValueTransform})
            if (const gdcm::DataSet* macro = item(*group, *seq)) frame_geometry(*macro, f);
    }

    void require_geometry() const {
        if (!m_have_position) fail("required tag " + tag_text(kPosition) + " is missing");
        if (!m_have_orientation) fail("required tag " + tag_text(kOrientation) + " is missing");
        if (!m_have_spacing) fail("required tag " + tag_text(kPixelSpacing) + " is missing");
    }
    void reset_found() const { m_have_position = m_have_orientation = m_have_spacing = false; }

private:
    std::string m_file;
    mutable bool m_have_position = false, m_have_orientation = false, m_have_spacing = false;
};

void quiet_gdcm() {
    static const bool once = [] {
        gdcm::Trace::SetDebug(false);
        gdcm::Trace::SetWarning(false);
        gdcm::Trace::SetError(false);
        return true;
    }();
    (void)once;
}

bool starts_with_pixel_data(const std::string& file, uint64_t offset) {
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return false;
    unsigned char b[4] = {0, 0, 0, 0};
    const bool ok = std::fseek(f, long(offset), SEEK_SET) == 0 && std::fread(b, 1, 4, f) == 4;
    std::fclose(f);
    return ok && b[0] == 0xE0 && b[1] == 0x7F && b[2] == 0x10 && b[3] == 0x00;
}

}  // namespace

bool has_dicm_magic(const std::string& file) {
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return false;
    char b[132];
    const size_t n = std::fread(b, 1, sizeof b, f);
    std::fclose(f);
    return n == sizeof b && std::memcmp(b + 128, "DICM", 4) == 0;
}

DicomFileHeader read_dicom_header(const std::string& file) {
    quiet_gdcm();
    check_dicom_structure(file);
    HeaderParser p(file);
    gdcm::Reader reader;
    reader.SetFileName(file.c_str());
    bool ok = false;
    try {
        // Stops at the pixel data element without reading it: listing stays cheap.
        ok = reader.ReadUpToTag(tag(kPixelData), {tag(kPixelData)});
    } catch (const std::exception& e) {
        p.fail(std::string("not a readable DICOM file (GDCM: ") + e.what() + ")");
    }
    if (!ok) p.fail("not a readable DICOM file (GDCM could not parse the header)");
    const gdcm::TransferSyntax ts = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
    if (ts == gdcm::TransferSyntax::ExplicitVRBigEndian)
        p.fail("the retired Explicit VR Big Endian transfer syntax is not supported (convert with gdcmconv --raw)");
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();

    DicomFileHeader h;
    h.file = file;
    h.encapsulated = ts.IsEncapsulated();
    // ReadUpToTag stops after the pixel data element's tag, VR and length (8 bytes implicit,
    // 12 explicit for OB/OW).
    h.pixel_value_offset = reader.GetStreamCurrentPosition();
    const uint64_t element_header = ts.IsImplicit() ? 8 : 12;
    h.series_uid = text(ds, kSeriesUid).value_or("");
    h.description = text(ds, kDescription).value_or("");
    h.modality = text(ds, kModality).value_or("");
    h.photometric = text(ds, kPhotometric).value_or("MONOCHROME2");
    // GDCM asserts on geometry and rescale elements whose explicit VR is not DS (its
    // ImageHelper reads them as decimal strings): refuse them here.
    for (const TagName* t : {&kPixelSpacing, &kThickness, &kBetween, &kPosition, &kOrientation, &kSlope, &kIntercept})
        if (const gdcm::DataElement* de = find(ds, *t)) {
            const gdcm::VR vr = de->GetVR();
            if (vr != gdcm::VR::DS && vr != gdcm::VR::INVALID && vr != gdcm::VR::UN)
                p.fail(tag_text(*t) + " is encoded as " + gdcm::VR::GetVRString(vr) + "; the standard says DS (decimal string)");
        }
    const int rows = p.need_us(ds, kRows), columns = p.need_us(ds, kColumns);
    if (rows <= 0 || columns <= 0)
        p.fail("image size " + std::to_string(columns) + " x " + std::to_string(rows) + " (Columns x Rows) is empty");
    h.bits_allocated = p.need_us(ds, kBitsAllocated);
    h.pixel_representation = p.need_us(ds, kPixelRepresentation);
    h.samples_per_pixel = find(ds, kSamples) ? p.need_us(ds, kSamples) : 1;
    if (h.bits_allocated != 8 && h.bits_allocated != 16 && h.bits_allocated != 32)
        p.fail(tag_text(kBitsAllocated) + " is " + std::to_string(h.bits_allocated) + " (8, 16 or 32 are read)");
    // GDCM asserts on inconsistent bit layouts: refuse them here.
    const int stored = p.need_us(ds, kBitsStored);
    if (stored < 1 || stored > h.bits_allocated)
        p.fail(tag_text(kBitsStored) + " is " + std::to_string(stored) + ", not 1 to BitsAllocated (" +
               std::to_string(h.bits_allocated) + ")");
    if (find(ds, kHighBit) && p.need_us(ds, kHighBit) != stored - 1)
        p.fail(tag_text(kHighBit) + " is " + std::to_string(p.need_us(ds, kHighBit)) + ", not BitsStored - 1 (" +
               std::to_string(stored - 1) + ")");
    if (h.pixel_representation != 0 && h.pixel_representation != 1)
        p.fail(tag_text(kPixelRepresentation) + " is " + std::to_string(h.pixel_representation) + " (0 or 1)");
    if (h.samples_per_pixel != 1)
        p.fail(tag_text(kSamples) + " is " + std::to_string(h.samples_per_pixel) +
               " (colour images are not volumes; voxray reads one sample per pixel)");
    if (h.photometric != "MONOCHROME2" && h.photometric != "MONOCHROME1")
        p.fail(tag_text(kPhotometric) + " is '" + h.photometric + "' (MONOCHROME1 or MONOCHROME2 are read)");
    // The reader stopped at the pixel data: its tag must be there (little endian E0 7F 10 00).
    if (h.pixel_value_offset < element_header || !starts_with_pixel_data(file, h.pixel_value_offset - element_header))
        p.fail("required tag " + tag_text(kPixelData) + " is missing (or the file is truncated before it)");

    int64_t frames = 1;
    if (auto n = p.numbers(ds, kFrames); !n.empty()) {
        if (n.size() != 1 || n[0] < 1 || n[0] > 1e6 || n[0] != std::floor(n[0]))
            p.fail(tag_text(kFrames) + " must be one whole number from 1 to 1000000");
        frames = int64_t(n[0]);
    }
    DicomFrame base;
    base.file = file;
    base.rows = rows, base.columns = columns;
    base.frames_in_file = int(frames);
    p.frame_geometry(ds, base);
    const gdcm::DataSet* shared = HeaderParser::item(ds, kShared);
    p.functional_group(shared, base);
    const bool enhanced = find(ds, kPerFrame) != nullptr;
    if (enhanced) {
        const gdcm::DataElement* de = find(ds, kPerFrame);
        gdcm::SmartPointer<gdcm::SequenceOfItems> sq = de->GetValueAsSQ();
        if (!sq || int64_t(sq->GetNumberOfItems()) != frames)
            p.fail(tag_text(kPerFrame) + " has " + std::to_string(sq ? sq->GetNumberOfItems() : 0) +
                   " items but " + tag_text(kFrames) + " is " + std::to_string(frames));
        for (int64_t i = 0; i < frames; ++i) {
            DicomFrame f = base;
            f.frame = int(i);
            p.functional_group(HeaderParser::item(ds, kPerFrame, size_t(i) + 1), f);
            h.frames.push_back(f);
        }
        p.require_geometry();
    } else {
        p.require_geometry();
        // A classic multi-frame object: frames stacked along the normal at SpacingBetweenSlices.
        double gap = 0;
        if (frames > 1) {
            auto g = p.numbers(ds, kBetween);
            if (g.size() != 1 || !(g[0] > 0))
                p.fail(std::to_string(frames) + " frames without per-frame positions need a positive " +
                       tag_text(kBetween));
            gap = g[0];
        }
        const Vec3d normal = glm::cross(base.row_dir, base.col_dir);
        for (int64_t i = 0; i < frames; ++i) {
            DicomFrame f = base;
            f.frame = int(i);
            f.position = base.position + double(i) * gap * normal;
            h.frames.push_back(f);
        }
    }
    return h;
}

}  // namespace voxray::io
