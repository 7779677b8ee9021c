#include "voxray/core/atomic_file.h"

#include <fstream>
#include <random>
#include <system_error>

#include <unistd.h>

#include "voxray/core/error.h"

namespace voxray {

std::filesystem::path temporary_path_beside(const std::filesystem::path& target) {
    // The random part only has to keep two writers of the same target apart; the pid keeps
    // processes apart, random_device keeps threads of one process apart.
    static thread_local std::mt19937_64 engine{std::random_device{}()};
    const std::string tag = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(engine() % 1000000000ull);
    std::filesystem::path temp = target;
    temp.replace_filename(target.stem().string() + tag + target.extension().string());
    return temp;
}

void write_atomically(const std::string& target, const std::function<void(const std::string& temp)>& write) {
    const std::filesystem::path temp = temporary_path_beside(target);
    auto discard = [&] {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
    };
    try {
        write(temp.string());
    } catch (const Error& e) {
        discard();
        throw Error(target + ": " + e.what());
    } catch (...) {
        discard();
        throw;
    }
    std::error_code ec;
    std::filesystem::rename(temp, target, ec);
    if (ec) {
        discard();
        throw Error(target + ": cannot replace it with the written file: " + ec.message());
    }
}

void write_text_atomically(const std::string& target, const std::string& text) {
    write_atomically(target, [&](const std::string& temp) {
        std::ofstream f(temp, std::ios::binary);
        f << text;
        f.close();
        if (!f) throw Error("cannot write " + temp);
    });
}

}  // namespace voxray
