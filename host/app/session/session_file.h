#pragma once
// The session file: every model (vertices bitwise, as raw doubles), its name, colour, opacity,
// visibility and metadata, the active module and what its "session.save" command returned.
// Plain C++ (no Qt, no host core) so that it is testable alone.
//
// Layout (little-endian):
//   "PLANNER-SESSION\0"   16 bytes magic
//   u32 format version, u32 CRC-32 of every byte after this field up to the trailer (format 2
//   on; 0 in format 1, which is still read, unchecked)
//   u64 n, then n bytes of manifest JSON (models without their arrays, with blob offsets)
//   the blobs: per model V (#V×3 double, row-major) then F (#F×3 int32, row-major)
//   "END-OF-SESSION\0\0"  16 bytes, then u64 length of everything before this trailer
// The trailer makes a truncated file (a crash, a full disk) detectable, not silently short.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/json.h"
#include "planner/mesh.h"

namespace planner::session {

constexpr unsigned kSessionFormatVersion = 2;

class SessionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct SessionModel {
    std::string id;
    std::string name;
    TriMesh mesh;  // decimetres
    Json metadata = Json::object();
    bool visible = true;
    std::array<double, 3> color{0.85, 0.7, 0.6};
    double opacity = 1.0;
};

// Who the plan is for, typed in the desktop (File > Patient details…). Kept in the session file
// and printed on the report only: never sent anywhere. Free text; dates as the surgeon typed them
// (the dialog proposes YYYY-MM-DD).
struct PatientFields {
    std::string name;
    std::string id;           // the clinic's patient number
    std::string dateOfBirth;
    std::string sessionDate;  // the date of the planning session
    bool empty() const { return name.empty() && id.empty() && dateOfBirth.empty() && sessionDate.empty(); }
    bool operator==(const PatientFields& o) const {
        return name == o.name && id == o.id && dateOfBirth == o.dateOfBirth && sessionDate == o.sessionDate;
    }
    bool operator!=(const PatientFields& o) const { return !(*this == o); }
};

struct Session {
    std::vector<SessionModel> models;
    PatientFields patient;         // manifest "patient" (absent in older files: empty)
    std::string activeModule;      // module id, empty for none
    Json moduleState = nullptr;    // the module's "session.save" result, null if it has none
    Json view = Json::object();    // host view state (camera, ...), free-form

    // --- compare (issue 13): what one module addressed to another and the host keeps for it
    // (host/module_mailbox.h), e.g. compare's suggested volume for fat grafting:
    // {addressee module id: {event type: event}}. Manifest key "mailbox"; absent: none.
    Json mailbox = Json::object();
    // --- end compare
};

// Writes `path` atomically: a temporary file beside it, flushed to disk, then renamed over
// `path`. Until the rename the previous session is untouched, so a crash or a full disk at
// any moment leaves either the old or the new session, never a broken one. Throws
// SessionError. Test hook: with PLANNER_TEST_KILL_DURING_SAVE=1 in the environment the
// process kills itself (SIGKILL) half-way through writing the temporary file.
void saveSession(const std::string& path, const Session& session);

// Throws SessionError for a missing, truncated or corrupt file (checksum), for anything but a
// regular file of at most kMaxSessionFileBytes (a FIFO, /dev/zero), and for a file of a newer
// format version ("... was written by a newer planner ...").
Session loadSession(const std::string& path);
// The same from the file's bytes; `path` names it in messages.
Session parseSession(const std::string& bytes, const std::string& path);

}  // namespace planner::session
