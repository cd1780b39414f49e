// Script files: only a regular file within the limit is read, and its shape is checked before a
// module is looked for.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "planner/host/script_file.h"
#include "planner/read_file.h"
#include "temp_folder.h"

using namespace planner::host;
namespace fs = std::filesystem;

namespace {

using planner::test::TempFolder;

std::string scriptError(const std::string& path) {
    try {
        readScriptFile(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(it was read)";
}

}  // namespace

TEST(ScriptFile, AFifoADeviceAndAnOversizedFileAreRefused) {
    TempFolder dir("planner-script-test");
    const std::string fifo = (dir.path() / "s.json").string();
    ASSERT_EQ(0, ::mkfifo(fifo.c_str(), 0600));
    EXPECT_NE(scriptError(fifo).find("named pipe"), std::string::npos) << scriptError(fifo);
    EXPECT_NE(scriptError("/dev/zero").find("not a regular file"), std::string::npos) << scriptError("/dev/zero");
    const std::string huge = (dir.path() / "huge.json").string();
    std::ofstream(huge) << "{";
    fs::resize_file(huge, planner::kMaxScriptFileBytes + 1);
    EXPECT_NE(scriptError(huge).find("more than a script may be"), std::string::npos) << scriptError(huge);
}

TEST(ScriptFile, ItsShapeIsChecked) {
    EXPECT_NO_THROW(parseScript(R"({"module":"echo","steps":[]})", "s"));
    EXPECT_THROW(parseScript("{", "s"), std::runtime_error);
    EXPECT_THROW(parseScript(R"({"module":7,"steps":[]})", "s"), std::runtime_error);
    EXPECT_THROW(parseScript(R"({"module":"echo","steps":{}})", "s"), std::runtime_error);
    EXPECT_THROW(parseScript(R"([1,2])", "s"), std::runtime_error);
}
