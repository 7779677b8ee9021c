// The malformed-input corpora (tests/data/malformed-*): each folder holds bad files and an
// EXPECTED.tsv, one line per file, "file<TAB>fragment" of the voxray::Error message it must give.
// The corpus tests share the reading of that table and the check that every file is listed.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "voxray/core/error.h"

namespace voxray::test {

// The message of the voxray::Error that `f` throws, or "(no error)".
inline std::string error_message(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

// Calls check(path, name, fragment) for every line of dir/EXPECTED.tsv, then expects every file
// of the folder with `extension` to have been listed. Returns how many were checked.
inline int for_each_corpus_entry(const std::string& dir, const std::string& extension,
                                 const std::function<void(const std::string& path, const std::string& name,
                                                          const std::string& fragment)>& check) {
    std::ifstream table(dir + "/EXPECTED.tsv");
    EXPECT_TRUE(table) << "missing " << dir << "/EXPECTED.tsv";
    std::string line;
    int checked = 0;
    while (std::getline(table, line)) {
        if (line.empty() || line[0] == '#') continue;
        const size_t tab = line.find('\t');
        if (tab == std::string::npos) {
            ADD_FAILURE() << "no tab in EXPECTED.tsv line: " << line;
            continue;
        }
        const std::string name = line.substr(0, tab);
        check(dir + "/" + name, name, line.substr(tab + 1));
        ++checked;
    }
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().extension() == extension;
    EXPECT_EQ(files, checked) << "every " << extension << " file in " << dir << " is listed in EXPECTED.tsv";
    return checked;
}

}  // namespace voxray::test
