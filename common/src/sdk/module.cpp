#include "planner/sdk/module.h"

#include <exception>
#include <stdexcept>
#include <string>

namespace planner::sdk {

Module::~Module() = default;

void Module::runOnMainThread(std::function<void()> task) {
    {
        std::lock_guard<std::mutex> lock(tasksMutex_);
        tasks_.push_back(std::move(task));
    }
    host_.requestMainThread();
}

void Module::drainMainThreadTasks() {
    std::vector<std::function<void()>> ready;
    {
        std::lock_guard<std::mutex> lock(tasksMutex_);
        ready.swap(tasks_);
    }
    for (auto& task : ready) {
        try {
            task();
        } catch (const std::exception& e) {
            host_.log(LogLevel::Error, std::string("a main-thread task failed: ") + e.what());
        } catch (...) {  // called through the C ABI: nothing may unwind into the host
            host_.log(LogLevel::Error, "a main-thread task failed (not a std::exception)");
        }
    }
}

namespace glue {

void replyJson(void* replyCtx, PlannerReplyFn reply, bool ok, const Json& value) {
    if (reply == nullptr) return;
    // Invalid UTF-8 in a message must not throw out of the ABI: replace it.
    const std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
    reply(replyCtx, ok ? 1 : 0, text.c_str());
}

void callModule(Module* module, const char* method, const char* argsJson, void* replyCtx, PlannerReplyFn reply) {
    try {
        Json args = Json::object();
        if (argsJson != nullptr && *argsJson != '\0') {
            args = Json::parse(argsJson, nullptr, false);
            if (args.is_discarded()) throw CommandError("the arguments are not valid JSON");
            if (args.is_null()) args = Json::object();
            if (!args.is_object()) throw CommandError("the arguments must be a JSON object");
        }
        replyJson(replyCtx, reply, true, module->call(method ? method : "", args));
    } catch (const std::runtime_error& e) {  // CommandError and the other errors written for a person
        replyJson(replyCtx, reply, false, Json{{"error", e.what()}});
    } catch (const std::invalid_argument& e) {
        replyJson(replyCtx, reply, false, Json{{"error", e.what()}});
    } catch (const std::exception& e) {
        // The module call's error boundary: a library's exception text (a JSON type error,
        // bad_alloc) is no message for a user. The detail goes to the log.
        const std::string where = std::string("command \"") + (method ? method : "") + "\"";
        module->logToHost(LogLevel::Error, "internal error in " + where + ": " + e.what());
        replyJson(replyCtx, reply, false, Json{{"error", "internal error in " + where + " (the details are in the log)"}});
    } catch (...) {
        replyJson(replyCtx, reply, false, Json{{"error", std::string("internal error in command \"") + (method ? method : "") + "\""}});
    }
}

void listCommands(const Module* module, void* replyCtx, PlannerReplyFn reply) {
    try {
        replyJson(replyCtx, reply, true, module->commands());
    } catch (const std::exception& e) {
        replyJson(replyCtx, reply, false, Json{{"error", e.what()}});
    } catch (...) {  // called through the C ABI: nothing may unwind into the host
        replyJson(replyCtx, reply, false, Json{{"error", "the command list failed"}});
    }
}

void onMainThread(Module* module) { module->drainMainThreadTasks(); }

void logCreateFailure(const PlannerHostV1* host, const char* moduleId, const char* what) {
    if (host && host->log) {
        const std::string message = std::string("module ") + (moduleId ? moduleId : "?") + " failed to start: " + what;
        host->log(host->host_ctx, PLANNER_LOG_ERROR, message.c_str());
    }
}

}  // namespace glue
}  // namespace planner::sdk
