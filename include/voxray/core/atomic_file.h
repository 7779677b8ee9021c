// Write-then-rename, so a reader never sees a half-written file and a failed write leaves an
// existing target as it was.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace voxray {

// A temporary path beside `target` (same directory, so the rename cannot cross file systems)
// that keeps the target's extension (OIIO picks an image format from it):
// "dir/out.png" -> "dir/out.tmp-<pid>-<random>.png".
std::filesystem::path temporary_path_beside(const std::filesystem::path& target);

// Calls write(temp) and renames temp over target. If write throws or the rename fails, the
// temporary is removed and a voxray::Error "target: reason" is thrown.
void write_atomically(const std::string& target, const std::function<void(const std::string& temp)>& write);

// `text` as the whole content of `target`, atomically.
void write_text_atomically(const std::string& target, const std::string& text);

}  // namespace voxray
