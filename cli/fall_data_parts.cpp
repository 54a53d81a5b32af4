#include "cli/fall_data_parts.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <functional>

#include <fmt/format.h>

#include "config/atomic_file.h"
#include "config/input_error.h"

namespace exoguard::cli {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kChunk = 1 << 16;

// Calls `sink` with the decompressed bytes of each part in order (concatenated gzip members too,
// as zcat reads them).
void readParts(const std::vector<fs::path>& parts, const std::function<void(const char*, std::size_t)>& sink) {
    std::vector<char> buf(kChunk);
    for (const fs::path& p : parts) {
        gzFile gz = gzopen(p.c_str(), "rb");
        if (!gz) throw InputError(fmt::format("{}: cannot be opened", p.string()));
        bool first = true;
        for (;;) {
            const int n = gzread(gz, buf.data(), static_cast<unsigned>(buf.size()));
            if (n < 0) {
                int code = 0;
                const std::string why = gzerror(gz, &code);
                gzclose(gz);
                throw InputError(fmt::format("{}: {}: expected a gzip part", p.string(), why));
            }
            // gzread passes a file that is not gzip through as it is; zcat refuses it.
            if (first && n > 0 && gzdirect(gz)) {
                gzclose(gz);
                throw InputError(fmt::format("{}: not gzip: expected a gzip part", p.string()));
            }
            first = false;
            if (n == 0) break;
            sink(buf.data(), static_cast<std::size_t>(n));
        }
        gzclose(gz);
    }
}

// gzip -9n: deflate at level 9 in a gzip wrapper whose header zlib writes with no file name and
// mtime 0 (deflateSetHeader is not called).
class GzipBuffer {
public:
    GzipBuffer() {
        if (deflateInit2(&m_z, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
            throw std::runtime_error("zlib: deflateInit2 failed");
    }
    ~GzipBuffer() { deflateEnd(&m_z); }
    GzipBuffer(const GzipBuffer&) = delete;
    GzipBuffer& operator=(const GzipBuffer&) = delete;

    void add(const char* data, std::size_t n) { run(data, n, Z_NO_FLUSH); }
    std::string finish() {
        run(nullptr, 0, Z_FINISH);
        return std::move(m_out);
    }

private:
    void run(const char* data, std::size_t n, int flush) {
        m_z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
        m_z.avail_in = static_cast<uInt>(n);
        unsigned char buf[kChunk];
        int rc;
        do {
            m_z.next_out = buf;
            m_z.avail_out = sizeof buf;
            rc = deflate(&m_z, flush);
            if (rc == Z_STREAM_ERROR) throw std::runtime_error("zlib: deflate failed");
            m_out.append(reinterpret_cast<const char*>(buf), sizeof buf - m_z.avail_out);
        } while (m_z.avail_out == 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
    }
    z_stream m_z{};
    std::string m_out;
};

}  // namespace

std::vector<fs::path> listFallDataParts(const fs::path& dir) {
    std::vector<fs::path> parts;
    if (!fs::is_directory(dir)) return parts;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        const std::string tail = ".csv.gz";
        if (name.rfind("part", 0) == 0 && name.size() >= 4 + tail.size() &&
            name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
            parts.push_back(e.path());
    }
    std::sort(parts.begin(), parts.end());
    return parts;
}

PackResult packFallData(const fs::path& csv, const fs::path& dir, int k) {
    std::ifstream in(csv, std::ios::binary);
    if (!in || !fs::is_regular_file(csv)) throw InputError(fmt::format("DATASET {}: no such file", csv.string()));
    fs::create_directories(dir);
    const std::vector<fs::path> parts = listFallDataParts(dir);
    // The parts must be the dataset's first lines, byte for byte, or they belong to another run.
    long long have = 0;
    std::size_t packedBytes = 0;
    bool prefix = true;
    char last = '\n';
    std::vector<char> theirs(kChunk);
    readParts(parts, [&](const char* data, std::size_t n) {
        if (!prefix) return;
        if (theirs.size() < n) theirs.resize(n);
        in.read(theirs.data(), static_cast<std::streamsize>(n));
        if (static_cast<std::size_t>(in.gcount()) != n || std::memcmp(theirs.data(), data, n) != 0) {
            prefix = false;
            return;
        }
        have += std::count(data, data + n, '\n');
        packedBytes += n;
        last = data[n - 1];
    });
    if (!prefix || last != '\n')
        throw NotAPrefix(fmt::format("{} does not hold a prefix of {}: its parts belong to another dataset",
                                     dir.string(), csv.string()));
    // Newline-terminated lines only: a line being written is not counted.
    long long total = have;
    std::vector<char> buf(kChunk);
    while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0)
        total += std::count(buf.data(), buf.data() + in.gcount(), '\n');
    const long long h = kFallDatasetHeaderLines;
    const long long keep = total < h ? 0 : (total - h) / k * k + h;
    PackResult r;
    r.samples_before = std::max(0LL, have - h);
    if (keep <= have) return r;
    in.clear();
    in.seekg(static_cast<std::streamoff>(packedBytes));
    GzipBuffer gz;
    for (long long lines = keep - have; lines > 0;) {
        in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
        const std::size_t n = static_cast<std::size_t>(in.gcount());
        if (n == 0) throw InputError(fmt::format("DATASET {}: shrank while it was read", csv.string()));
        std::size_t take = 0;
        while (take < n && lines > 0)
            if (buf[take++] == '\n') --lines;
        gz.add(buf.data(), take);
    }
    r.part = dir / fmt::format("part{:03d}.csv.gz", parts.size());
    writeFileAtomically(r.part, gz.finish());
    r.first_sample = r.samples_before;
    r.last_sample = keep - h - 1;
    return r;
}

void joinFallDataParts(const fs::path& dir, const fs::path& out) {
    const std::vector<fs::path> parts = listFallDataParts(dir);
    if (parts.empty())
        throw InputError(fmt::format("--data-dir {}: no part*.csv.gz (exoguard dataset pack writes them)", dir.string()));
    const fs::path tmp = out.string() + ".tmp";
    try {
        std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
        if (!o) throw std::runtime_error(fmt::format("{}: cannot be written", tmp.string()));
        readParts(parts, [&](const char* data, std::size_t n) { o.write(data, static_cast<std::streamsize>(n)); });
        o.close();
        if (!o) throw std::runtime_error(fmt::format("{}: write failed", tmp.string()));
        fs::rename(tmp, out);
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

}  // namespace exoguard::cli
