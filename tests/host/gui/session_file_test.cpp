// The session file: bitwise round trip, refusal of newer versions and broken files, and a
// save killed half-way leaving the previous session loadable.
#include <cmath>
#include <csignal>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "planner/read_file.h"
#include "session_file.h"

using namespace planner;
using namespace planner::session;

namespace {

std::filesystem::path tempDir() {
    auto dir = std::filesystem::temp_directory_path() / ("planner-session-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

// Coordinates that do not survive a text round trip (full 17 digits, a subnormal, -0).
SessionModel awkwardModel(const std::string& id, int n) {
    SessionModel m;
    m.id = id;
    m.name = "model " + id + " — ünïcode";
    std::mt19937_64 rng(42 + n);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    m.mesh.V.resize(n, 3);
    for (int i = 0; i < n; ++i) m.mesh.V.row(i) << u(rng) / 3.0, u(rng) * 1e-7, u(rng) + 1e3;
    m.mesh.V(0, 0) = 4.9e-324;
    m.mesh.V(0, 1) = -0.0;
    m.mesh.F.resize(n - 2, 3);
    for (int t = 0; t < n - 2; ++t) m.mesh.F.row(t) << 0, t + 1, t + 2;
    m.metadata = Json{{"result", {{"volume_cm3", 10.000000000000002}, {"markers", {{1, 2, 3}, {4, 5, 6}}}}}};
    m.color = {0.1, 0.2, 0.3};
    m.opacity = 0.5;
    m.visible = false;
    return m;
}

Session sampleSession() {
    Session s;
    s.models.push_back(awkwardModel("m1", 1000));
    s.models.push_back(awkwardModel("m3", 17));
    s.activeModule = "fat-grafting";
    s.moduleState = Json{{"step", 3}, {"markers", Json::array({{0.1, 0.2, 0.3}})}};
    s.patient = PatientFields{"Zoë O'Brien, \"Jo\"", "P-0042", "1980-02-29", "2026-12-15"};
    return s;
}

void expectSame(const Session& a, const Session& b) {
    ASSERT_EQ(a.models.size(), b.models.size());
    for (size_t i = 0; i < a.models.size(); ++i) {
        const auto& x = a.models[i];
        const auto& y = b.models[i];
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.name, y.name);
        ASSERT_EQ(x.mesh.V.rows(), y.mesh.V.rows());
        ASSERT_EQ(x.mesh.F.rows(), y.mesh.F.rows());
        EXPECT_EQ(0, std::memcmp(x.mesh.V.data(), y.mesh.V.data(), sizeof(double) * x.mesh.V.size())) << "vertices differ";
        EXPECT_EQ(0, std::memcmp(x.mesh.F.data(), y.mesh.F.data(), sizeof(int) * x.mesh.F.size()));
        EXPECT_EQ(x.metadata, y.metadata);
        EXPECT_EQ(x.color, y.color);
        EXPECT_EQ(x.opacity, y.opacity);
        EXPECT_EQ(x.visible, y.visible);
    }
    EXPECT_EQ(a.activeModule, b.activeModule);
    EXPECT_EQ(a.moduleState, b.moduleState);
    EXPECT_EQ(a.mailbox, b.mailbox);
    EXPECT_EQ(a.patient.name, b.patient.name);
    EXPECT_EQ(a.patient.id, b.patient.id);
    EXPECT_EQ(a.patient.dateOfBirth, b.patient.dateOfBirth);
    EXPECT_EQ(a.patient.sessionDate, b.patient.sessionDate);
}

}  // namespace

TEST(SessionFile, RoundTripIsBitwise) {
    const auto path = (tempDir() / "a.planner").string();
    const Session s = sampleSession();
    saveSession(path, s);
    const Session back = loadSession(path);
    expectSame(s, back);
    EXPECT_TRUE(std::signbit(back.models[0].mesh.V(0, 1)));
}

TEST(SessionFile, NewerFormatIsRefusedWithAMessage) {
    const auto path = (tempDir() / "newer.planner").string();
    saveSession(path, sampleSession());
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(16);
        const uint32_t future = kSessionFormatVersion + 1;
        f.write(reinterpret_cast<const char*>(&future), 4);
    }
    try {
        loadSession(path);
        FAIL() << "a newer session loaded";
    } catch (const SessionError& e) {
        EXPECT_NE(std::string(e.what()).find("newer planner"), std::string::npos) << e.what();
    }
}

TEST(SessionFile, TruncatedAndForeignFilesAreRefused) {
    const auto dir = tempDir();
    const auto path = (dir / "cut.planner").string();
    saveSession(path, sampleSession());
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, size - 100);
    EXPECT_THROW(loadSession(path), SessionError);
    std::ofstream((dir / "foreign.planner").string()) << "solid cube\nendsolid\n";
    EXPECT_THROW(loadSession((dir / "foreign.planner").string()), SessionError);
    EXPECT_THROW(loadSession((dir / "missing.planner").string()), SessionError);
}

TEST(SessionFile, KilledDuringSaveLeavesThePreviousSession) {
    const auto path = (tempDir() / "crash.planner").string();
    const Session previous = sampleSession();
    saveSession(path, previous);

    Session next = sampleSession();
    next.models.push_back(awkwardModel("m9", 200000));  // several MB: the kill lands mid-write
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::setenv("PLANNER_TEST_KILL_DURING_SAVE", "1", 1);
        try {
            saveSession(path, next);
        } catch (...) {
        }
        ::_exit(0);  // not reached: the hook kills the child half-way
    }
    int status = 0;
    ASSERT_EQ(child, ::waitpid(child, &status, 0));
    ASSERT_TRUE(WIFSIGNALED(status)) << "the save was not interrupted";
    EXPECT_EQ(SIGKILL, WTERMSIG(status));
    expectSame(previous, loadSession(path));

    // The next save goes through and replaces it.
    saveSession(path, next);
    expectSame(next, loadSession(path));
}

namespace {

std::string loadError(const std::string& path) {
    try {
        loadSession(path);
    } catch (const SessionError& e) {
        return e.what();
    }
    return "(it loaded)";
}

}  // namespace

TEST(SessionFile, OnlyRegularFilesWithinTheLimitAreRead) {
    const auto dir = tempDir();
    const std::string fifo = (dir / "fifo.planner").string();
    ::unlink(fifo.c_str());
    ASSERT_EQ(0, ::mkfifo(fifo.c_str(), 0600));
    // Opened without blocking, so no writer is needed for the test to finish.
    EXPECT_NE(loadError(fifo).find("named pipe"), std::string::npos) << loadError(fifo);
    EXPECT_NE(loadError("/dev/zero").find("character device"), std::string::npos) << loadError("/dev/zero");
    EXPECT_NE(loadError(dir.string()).find("folder"), std::string::npos) << loadError(dir.string());
    // A sparse file: its size is refused before a byte of it is read.
    const std::string huge = (dir / "huge.planner").string();
    std::ofstream(huge) << "x";
    std::filesystem::resize_file(huge, kMaxSessionFileBytes + 1);
    EXPECT_NE(loadError(huge).find("more than a session file may be"), std::string::npos) << loadError(huge);
    std::filesystem::remove(huge);
}

TEST(SessionFile, ACorruptedMeshByteIsRefusedByTheChecksum) {
    const auto path = (tempDir() / "bitflip.planner").string();
    saveSession(path, sampleSession());
    std::string bytes;
    {
        std::ifstream in(path, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    // One bit of a vertex coordinate, well inside the blobs (the end marker stays intact).
    bytes[bytes.size() - 5000] ^= 0x10;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    EXPECT_NE(loadError(path).find("checksum"), std::string::npos) << loadError(path);
}

TEST(SessionFile, AFormat1SessionWithoutChecksumStillLoads) {
    const auto path = (tempDir() / "v1.planner").string();
    const Session session = sampleSession();
    saveSession(path, session);
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        const uint32_t header[2] = {1, 0};  // format 1, no checksum
        f.seekp(16);
        f.write(reinterpret_cast<const char*>(header), sizeof header);
    }
    expectSame(session, loadSession(path));
}

// compare (issue 13): the host's kept events (compare's suggested volume for fat grafting) are in
// the session; a session without them (an older one) has none.
TEST(SessionFile, TheMailboxOfSuggestionsRoundTrips) {
    const auto path = (tempDir() / "mailbox.planner").string();
    Session s = sampleSession();
    s.mailbox = Json{{"fat-grafting", {{"volume.suggested", {{"type", "volume.suggested"}, {"for_module", "fat-grafting"},
                                                             {"from_module", "compare"}, {"volume_cm3", 6.543210987654321}}}}}};
    saveSession(path, s);
    EXPECT_EQ(loadSession(path).mailbox, s.mailbox);
    saveSession(path, sampleSession());
    EXPECT_EQ(loadSession(path).mailbox, Json::object());
}
