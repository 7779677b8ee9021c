# Volume readers and the NRRD and OpenVDB writers (include/voxray/volume/io/read_volume.h). Hand-written
# parsers; DICOM through GDCM (libgdcm-dev), OpenVDB through libopenvdb (both found in
# cmake/dependencies.cmake); NIfTI uses only the header struct of Debian's libnifti2-dev
# (nifti_reader.cpp says why).
target_sources(voxray_lib PRIVATE
  read_volume.cpp
  data_stream.cpp
  data_files.cpp
  text_header.cpp
  raw_reader.cpp
  nrrd_header.cpp
  nrrd_reader.cpp
  nrrd_writer.cpp
  metaimage_reader.cpp
  nifti_reader.cpp
  tiff_stack_reader.cpp
  dicom_structure.cpp
  dicom_tags.cpp
  dicom_series_scan.cpp
  dicom_geometry.cpp
  dicom_resample.cpp
  dicom_reader.cpp
  vdb_header.cpp
  vdb_tree_check.cpp
  vdb_reader.cpp
  vdb_writer.cpp)
if(NOT EXISTS /usr/include/nifti/nifti1.h)
  message(FATAL_ERROR "voxray needs <nifti/nifti1.h>: install the Debian package 'libnifti2-dev'")
endif()
