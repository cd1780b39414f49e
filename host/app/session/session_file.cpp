#include "session_file.h"

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>

#include <unistd.h>

#include "planner/checksum.h"
#include "planner/files/write_file_atomically.h"
#include "planner/read_file.h"

namespace planner::session {

namespace {

constexpr char kMagic[16] = {'P', 'L', 'A', 'N', 'N', 'E', 'R', '-', 'S', 'E', 'S', 'S', 'I', 'O', 'N', '\0'};
constexpr char kTrailer[16] = {'E', 'N', 'D', '-', 'O', 'F', '-', 'S', 'E', 'S', 'S', 'I', 'O', 'N', '\0', '\0'};

// The header's second u32 holds the CRC-32 of everything from the manifest length to the
// trailer (format 2 on).
constexpr size_t kChecksumAt = 20;
constexpr size_t kChecksummedFrom = 24;
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr bool kVerifyChecksum = false;  // a fuzzer's mutations must reach the parser
#else
constexpr bool kVerifyChecksum = true;
#endif

static_assert(sizeof(double) == 8 && sizeof(int) == 4, "session blobs assume 8-byte doubles, 4-byte ints");

bool hostIsLittleEndian() {
    const uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
}

void appendBytes(std::string& out, const void* data, size_t n) { out.append(static_cast<const char*>(data), n); }
void appendU32(std::string& out, uint32_t v) { appendBytes(out, &v, 4); }
void appendU64(std::string& out, uint64_t v) { appendBytes(out, &v, 8); }

// The test hook (PLANNER_TEST_KILL_DURING_SAVE=1): write(2) that dies half-way through the
// temporary file, as a crash would.
files::AtomicWriteOptions saveOptions(std::size_t total) {
    files::AtomicWriteOptions options;
    const char* hook = std::getenv("PLANNER_TEST_KILL_DURING_SAVE");
    if (!hook || std::string(hook) != "1") return options;
    auto done = std::make_shared<std::size_t>(0);
    options.write = [done, half = total / 2](int fd, const char* data, std::size_t size) -> long {
        if (*done >= half) {
            ::fsync(fd);
            ::raise(SIGKILL);
        }
        const ssize_t n = ::write(fd, data, std::min(size, half - *done));
        if (n > 0) *done += static_cast<std::size_t>(n);
        return static_cast<long>(n);
    };
    return options;
}

Json modelManifest(const SessionModel& m, uint64_t vOffset, uint64_t fOffset) {
    return Json{{"id", m.id},
                {"name", m.name},
                {"metadata", m.metadata},
                {"visible", m.visible},
                {"color", m.color},
                {"opacity", m.opacity},
                {"vertex_count", m.mesh.V.rows()},
                {"triangle_count", m.mesh.F.rows()},
                {"vertices_offset", vOffset},
                {"triangles_offset", fOffset}};
}

class Reader {
public:
    Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
    const char* take(uint64_t n, const char* what) {
        if (n > bytes_.size() - pos_) throw SessionError(path_ + ": truncated (while reading " + what + ")");
        const char* p = bytes_.data() + pos_;
        pos_ += n;
        return p;
    }
    template <class T>
    T value(const char* what) {
        T v;
        std::memcpy(&v, take(sizeof(T), what), sizeof(T));
        return v;
    }
    uint64_t pos() const { return pos_; }

private:
    const std::string& bytes_;
    const std::string& path_;
    uint64_t pos_ = 0;
};

}  // namespace

void saveSession(const std::string& path, const Session& session) {
    if (!hostIsLittleEndian()) throw SessionError("sessions are written on little-endian machines only");
    // The blobs first (offsets are relative to the start of the blob section).
    std::string blobs;
    Json models = Json::array();
    for (const SessionModel& m : session.models) {
        const uint64_t vOffset = blobs.size();
        appendBytes(blobs, m.mesh.V.data(), sizeof(double) * static_cast<size_t>(m.mesh.V.size()));
        const uint64_t fOffset = blobs.size();
        appendBytes(blobs, m.mesh.F.data(), sizeof(int) * static_cast<size_t>(m.mesh.F.size()));
        models.push_back(modelManifest(m, vOffset, fOffset));
    }
    const Json manifest{{"format_version", kSessionFormatVersion},
                        {"written_by", "planner"},
                        {"models", models},
                        {"active_module", session.activeModule},
                        {"module_state", session.moduleState},
                        {"view", session.view},
                        {"mailbox", session.mailbox},  // compare (issue 13)
                        {"patient", {{"name", session.patient.name},
                                     {"id", session.patient.id},
                                     {"date_of_birth", session.patient.dateOfBirth},
                                     {"session_date", session.patient.sessionDate}}}};
    const std::string manifestText = manifest.dump();

    std::string bytes;
    bytes.reserve(64 + manifestText.size() + blobs.size());
    appendBytes(bytes, kMagic, sizeof kMagic);
    appendU32(bytes, kSessionFormatVersion);
    appendU32(bytes, 0);  // the checksum, filled in below
    appendU64(bytes, manifestText.size());
    bytes += manifestText;
    bytes += blobs;
    const uint64_t bodyLength = bytes.size();
    const uint32_t checksum = crc32(bytes.data() + kChecksummedFrom, bytes.size() - kChecksummedFrom);
    std::memcpy(bytes.data() + kChecksumAt, &checksum, 4);
    appendBytes(bytes, kTrailer, sizeof kTrailer);
    appendU64(bytes, bodyLength);

    try {
        files::writeFileAtomically(path, bytes, saveOptions(bytes.size()));
    } catch (const files::FileWriteError& e) {
        throw SessionError(std::string("cannot save the session: ") + e.what());
    }
}

Session loadSession(const std::string& path) {
    std::string bytes;
    try {
        bytes = readRegularFile(path, kMaxSessionFileBytes, "session file");
    } catch (const FileReadError& e) {
        throw SessionError(std::string("cannot open session ") + e.what());
    }
    return parseSession(bytes, path);
}

Session parseSession(const std::string& bytes, const std::string& path) {
    if (!hostIsLittleEndian()) throw SessionError("sessions are read on little-endian machines only");
    Reader r(bytes, path);
    if (std::memcmp(r.take(sizeof kMagic, "the header"), kMagic, sizeof kMagic) != 0)
        throw SessionError(path + " is not a planner session");
    const uint32_t version = r.value<uint32_t>("the version");
    if (version > kSessionFormatVersion)
        throw SessionError(path + " was written by a newer planner (session format " + std::to_string(version) +
                           "; this planner reads up to format " + std::to_string(kSessionFormatVersion) +
                           "). Update planner to open it.");
    if (version == 0) throw SessionError(path + ": invalid session format version 0");
    const uint32_t storedChecksum = r.value<uint32_t>("the header");

    if (bytes.size() < sizeof kTrailer + 8 + r.pos())
        throw SessionError(path + ": truncated (no end marker; the save did not complete)");
    const size_t trailerAt = bytes.size() - 8 - sizeof kTrailer;
    uint64_t bodyLength;
    std::memcpy(&bodyLength, bytes.data() + bytes.size() - 8, 8);
    if (std::memcmp(bytes.data() + trailerAt, kTrailer, sizeof kTrailer) != 0 || bodyLength != trailerAt)
        throw SessionError(path + ": truncated or corrupt (bad end marker; the save did not complete)");
    // Format 1 had no checksum (its field is 0); from format 2 on every body byte is covered.
    if (version >= 2) {
        const uint32_t actual = crc32(bytes.data() + kChecksummedFrom, trailerAt - kChecksummedFrom);
        if (kVerifyChecksum && actual != storedChecksum)
            throw SessionError(path + ": corrupt (its checksum does not match its contents: the file was changed or "
                                      "damaged after it was saved)");
    }

    const uint64_t manifestLength = r.value<uint64_t>("the manifest length");
    if (manifestLength > trailerAt - r.pos()) throw SessionError(path + ": manifest longer than the file");
    const char* manifestText = r.take(manifestLength, "the manifest");
    Json manifest;
    try {
        manifest = Json::parse(manifestText, manifestText + manifestLength);
    } catch (const std::exception& e) {
        throw SessionError(path + ": unreadable manifest: " + e.what());
    }
    const uint64_t blobStart = r.pos();
    const uint64_t blobLength = trailerAt - blobStart;

    Session session;
    try {
        session.activeModule = manifest.value("active_module", std::string());
        session.moduleState = manifest.contains("module_state") ? manifest["module_state"] : Json();
        session.view = manifest.value("view", Json::object());
        session.mailbox = manifest.value("mailbox", Json::object());  // compare (issue 13)
        if (!session.mailbox.is_object()) session.mailbox = Json::object();  // a suggestion is not worth refusing the work
        if (const Json patient = manifest.value("patient", Json::object()); patient.is_object()) {
            session.patient.name = patient.value("name", std::string());
            session.patient.id = patient.value("id", std::string());
            session.patient.dateOfBirth = patient.value("date_of_birth", std::string());
            session.patient.sessionDate = patient.value("session_date", std::string());
        }
        for (const Json& jm : manifest.at("models")) {
            SessionModel m;
            m.id = jm.at("id").get<std::string>();
            m.name = jm.at("name").get<std::string>();
            m.metadata = jm.value("metadata", Json::object());
            m.visible = jm.value("visible", true);
            m.color = jm.value("color", m.color);
            m.opacity = jm.value("opacity", 1.0);
            const uint64_t nv = jm.at("vertex_count").get<uint64_t>();
            const uint64_t nf = jm.at("triangle_count").get<uint64_t>();
            const uint64_t vOff = jm.at("vertices_offset").get<uint64_t>();
            const uint64_t fOff = jm.at("triangles_offset").get<uint64_t>();
            const uint64_t vBytes = nv * 3 * sizeof(double), fBytes = nf * 3 * sizeof(int);
            if (nv > blobLength || nf > blobLength || vOff > blobLength || vBytes > blobLength - vOff ||
                fOff > blobLength || fBytes > blobLength - fOff)
                throw SessionError(path + ": model " + m.id + " points outside the file");
            m.mesh.V.resize(static_cast<Eigen::Index>(nv), 3);
            m.mesh.F.resize(static_cast<Eigen::Index>(nf), 3);
            // An empty matrix has no data pointer, and memcpy's may not be null even for 0 bytes
            // (found by fuzz_session under UBSan).
            if (vBytes > 0) std::memcpy(m.mesh.V.data(), bytes.data() + blobStart + vOff, vBytes);
            if (fBytes > 0) std::memcpy(m.mesh.F.data(), bytes.data() + blobStart + fOff, fBytes);
            session.models.push_back(std::move(m));
        }
    } catch (const SessionError&) {
        throw;
    } catch (const std::exception& e) {
        throw SessionError(path + ": invalid manifest: " + e.what());
    }
    return session;
}

}  // namespace planner::session
