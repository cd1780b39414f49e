#include "planner/json_overflow.h"

#include "planner/json.h"

namespace planner {
namespace {

// Tracks the path of the value being read; stops at the first error.
class PathTracker {
public:
    using number_integer_t = Json::number_integer_t;
    using number_unsigned_t = Json::number_unsigned_t;
    using number_float_t = Json::number_float_t;
    using string_t = Json::string_t;
    using binary_t = Json::binary_t;

    JsonOverflow result;

    bool null() { return value(); }
    bool boolean(bool) { return value(); }
    bool number_integer(number_integer_t) { return value(); }
    bool number_unsigned(number_unsigned_t) { return value(); }
    bool number_float(number_float_t, const string_t&) { return value(); }
    bool string(string_t&) { return value(); }
    bool binary(binary_t&) { return value(); }
    bool start_object(std::size_t) {
        value();
        frames_.push_back({false, -1, {}});
        return true;
    }
    bool key(string_t& k) {
        frames_.back().key = k;
        return true;
    }
    bool end_object() {
        frames_.pop_back();
        return true;
    }
    bool start_array(std::size_t) {
        value();
        frames_.push_back({true, -1, {}});
        return true;
    }
    bool end_array() {
        frames_.pop_back();
        return true;
    }
    bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& e) {
        if (e.id == 406) {  // "number overflow": the value that was about to be read
            result.found = true;
            result.token = token;
            value();
            for (const auto& f : frames_) result.path.push_back(f.array ? std::to_string(f.index) : f.key);
        }
        return false;
    }

private:
    struct Frame {
        bool array;
        long long index;
        std::string key;
    };
    bool value() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        return true;
    }
    std::vector<Frame> frames_;
};

}  // namespace

JsonOverflow findJsonOverflow(const std::string& text) {
    PathTracker tracker;
    try {
        Json::sax_parse(text, &tracker);
    } catch (...) {
        // sax_parse does not throw for syntax errors with a SAX that returns false; be safe anyway.
    }
    return tracker.result;
}

}  // namespace planner
