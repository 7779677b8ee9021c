# Volume readers/writer tests. Every file they read is written by the test itself, except the
# malformed corpora in tests/data/malformed, malformed-dicom and malformed-vdb, and the optional
# /work/shared data tests (the cranium VDB runs /work/shared/tools/cycles_peer/make_vdb.py).
target_sources(voxray_tests PRIVATE
  nrrd_reader_test.cpp
  nrrd_writer_test.cpp
  metaimage_reader_test.cpp
  nifti_reader_test.cpp
  raw_tiff_test.cpp
  malformed_corpus_test.cpp
  shared_data_test.cpp
  dicom_geometry_test.cpp
  dicom_reader_test.cpp
  dicom_compressed_test.cpp
  vdb_roundtrip_test.cpp
  vdb_openvdb_test.cpp
  vdb_corpus_test.cpp
  vdb_tree_check_test.cpp
  vdb_classified_test.cpp)
