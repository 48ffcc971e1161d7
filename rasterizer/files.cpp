// Atomic file output: a temporary file beside the target, then rename().
#include <linework/linework.hpp>

#include <cerrno>
#include <random>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lw {
namespace {

// The one-line error of a failed write.
[[noreturn]] void fail(const std::string& path, int err) {
    throw Error("cannot write " + path + ": " + std::generic_category().message(err));
}

// A fresh name "<path>.tmp-XXXXXX" with six random letters or digits.
std::string temp_name(const std::string& path, std::mt19937& rng) {
    static constexpr char kChars[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    std::uniform_int_distribution<int> pick(0, sizeof kChars - 2);
    std::string name = path + ".tmp-";
    for (int i = 0; i < 6; ++i) name += kChars[pick(rng)];
    return name;
}

// Creates the temporary file as mkstemp does (O_EXCL, retried on a name
// clash), but with mode 0666 so that the kernel applies the umask (and any
// default ACL) exactly as for an ordinary new file. Sets `tmp`.
int create_temp(const std::string& path, std::string& tmp) {
    std::mt19937 rng(std::random_device{}());
    for (int attempt = 0; attempt < 100; ++attempt) {
        tmp = temp_name(path, rng);
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) return fd;
        if (errno != EEXIST) fail(path, errno);
    }
    fail(path, EEXIST);
}

// Writes every byte, retrying short writes and interruptions; 0 or errno.
int write_all(int fd, std::string_view bytes) {
    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    return 0;
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view bytes) {
    // Refuse an empty path and an existing directory up front.
    if (path.empty()) throw Error("cannot write an empty path");
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail(path, EISDIR);
    // Temporary file in the same directory.
    std::string tmp;
    const int fd = create_temp(path, tmp);
    // Write and close, checking both.
    int err = write_all(fd, bytes);
    if (::close(fd) != 0 && err == 0) err = errno;
    // Move it over the target.
    if (err == 0 && ::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
    // On any failure leave nothing behind.
    if (err != 0) {
        ::unlink(tmp.c_str());
        fail(path, err);
    }
}

}  // namespace lw
