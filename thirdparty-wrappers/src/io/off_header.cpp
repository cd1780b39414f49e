// OFF's header announces its counts; assimp reserves them before reading a single vertex, so a
// header of "4000000000 4000000000 0" ends in std::bad_alloc. Checked here against the file's
// size first: every vertex takes at least 6 bytes ("0 0 0\n"), every face at least 8 ("3 0 1 2\n").
#include <cctype>
#include <cstdint>
#include <limits>
#include <sstream>

#include "mesh_io_detail.h"

namespace planner::io::detail {
namespace {

// The next whitespace-separated word, skipping '#' comments to the end of their line.
bool nextWord(const std::string& bytes, std::size_t& at, std::string& word) {
    word.clear();
    while (at < bytes.size()) {
        const unsigned char c = static_cast<unsigned char>(bytes[at]);
        if (c == '#') {
            while (at < bytes.size() && bytes[at] != '\n') ++at;
        } else if (std::isspace(c)) {
            ++at;
        } else {
            break;
        }
    }
    while (at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at])) && bytes[at] != '#')
        word.push_back(bytes[at++]);
    return !word.empty();
}

bool wholeCount(const std::string& word, std::uint64_t& value) {
    if (word.empty() || word.size() > 19) return false;
    value = 0;
    for (char c : word) {
        if (c < '0' || c > '9') return false;
        value = value * 10 + static_cast<std::uint64_t>(c - '0');
    }
    return true;
}

}  // namespace

void checkOffHeader(const std::string& name, const std::string& bytes) {
    std::size_t at = 0;
    std::string word;
    if (!nextWord(bytes, at, word)) throw MeshFileError(name + ": an empty OFF file");
    // The keyword (OFF, COFF, NOFF, STOFF, 4OFF, ...) is optional; its "n" variant has a dimension first.
    if (word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0) {
        if (word.find('n') != std::string::npos && !nextWord(bytes, at, word))
            throw MeshFileError(name + ": the OFF header ends early");
        if (!nextWord(bytes, at, word)) throw MeshFileError(name + ": the OFF header has no vertex count");
    }
    std::uint64_t vertices = 0, faces = 0;
    std::string facesWord;
    if (!wholeCount(word, vertices) || !nextWord(bytes, at, facesWord) || !wholeCount(facesWord, faces))
        throw MeshFileError(name + ": the OFF header's counts are not whole numbers (\"" + word.substr(0, 20) + " " +
                            facesWord.substr(0, 20) + "\")");
    const std::uint64_t limit = static_cast<std::uint64_t>(std::numeric_limits<int>::max());
    const std::uint64_t needed = vertices * 6 + faces * 8;  // may wrap only when a count is over the limit
    if (vertices > limit || faces > limit || needed > bytes.size()) {
        std::ostringstream message;
        message << name << ": the OFF header announces " << vertices << " vertices and " << faces
                << " faces, more than a file of " << bytes.size() << " bytes can hold (truncated or corrupt file)";
        throw MeshFileError(message.str());
    }
}

}  // namespace planner::io::detail
