#include "planner/host/module_instance.h"

#include <atomic>
#include <cstring>
#include <map>
#include <stdexcept>

#include "module_crash_report.h"

namespace planner::host {

// Everything the module's C callbacks reach. Tasks queued for the main thread hold it weakly,
// so an event that arrives after the module is gone is dropped, not delivered to freed memory.
struct ModuleInstance::Bridge : std::enable_shared_from_this<Bridge> {
    ModelStore& store;
    MainThreadQueue& mainThread;
    LogListener logListener;
    std::map<int, EventListener> listeners;
    int nextToken = 1;
    void* instance = nullptr;
    std::string moduleId;
    const PlannerMainThreadV1* mainIface = nullptr;
    std::atomic<bool> alive{true};
    std::atomic<bool> mainThreadRequested{false};
    PlannerHostV1 host{};

    Bridge(ModelStore& s, MainThreadQueue& q, LogListener log) : store(s), mainThread(q), logListener(std::move(log)) {}

    static Bridge* self(void* ctx) { return static_cast<Bridge*>(ctx); }

    // Every callback a module calls returns normally: nothing may unwind into a module's C
    // code (a std::bad_alloc, a listener's error). A failure reaches the module as the
    // callback's failure value where it has one and is otherwise dropped.
    static void log(void* ctx, int level, const char* message) noexcept {
        try {
            auto* b = self(ctx);
            if (b->logListener) b->logListener(level, message ? message : "");
        } catch (...) {
        }
    }

    static void postEvent(void* ctx, const char* eventJson) noexcept {
        try {
            auto* b = self(ctx);
            Json event = Json::parse(eventJson ? eventJson : "", nullptr, false);
            if (!event.is_object()) return;
            std::weak_ptr<Bridge> weak = b->shared_from_this();
            b->mainThread.post([weak, event = std::move(event)] {
                auto bridge = weak.lock();
                if (!bridge || !bridge->alive) return;
                const auto listeners = bridge->listeners;  // a listener may unsubscribe
                for (const auto& [token, listener] : listeners) listener(event);
            });
        } catch (...) {
        }
    }

    static void requestMainThread(void* ctx) noexcept {
        try {
            requestMainThreadOrThrow(ctx);
        } catch (...) {
            self(ctx)->mainThreadRequested = false;  // not queued: a later request may try again
        }
    }
    static void requestMainThreadOrThrow(void* ctx) {
        auto* b = self(ctx);
        if (b->mainThreadRequested.exchange(true)) return;  // one pending call is enough
        std::weak_ptr<Bridge> weak = b->shared_from_this();
        b->mainThread.post([weak] {
            auto bridge = weak.lock();
            if (!bridge) return;
            bridge->mainThreadRequested = false;
            if (bridge->alive && bridge->mainIface && bridge->instance) {
                ModuleCallScope scope(bridge->moduleId, "its main-thread callback");
                bridge->mainIface->on_main_thread(bridge->instance);
            }
        });
    }

    // ---- the model store, main thread only
    static void storeList(void* ctx, void* replyCtx, PlannerReplyFn reply) noexcept {
        std::string text;
        try {
            auto* b = self(ctx);
            Json list = Json::array();
            for (const auto& id : b->store.ids()) {
                const StoredModel* m = b->store.find(id);
                list.push_back({{"id", m->id}, {"name", m->name}, {"vertex_count", m->mesh.V.rows()},
                                {"triangle_count", m->mesh.F.rows()}, {"metadata", m->metadata}});
            }
            text = list.dump(-1, ' ', false, Json::error_handler_t::replace);
        } catch (...) {
            reply(replyCtx, 0, R"({"error":"the model list could not be built"})");
            return;
        }
        reply(replyCtx, 1, text.c_str());
    }

    static int storeGet(void* ctx, const char* id, void* sinkCtx,
                        void (*sink)(void*, const PlannerMeshView*, const char*)) noexcept {
        const StoredModel* m = nullptr;
        std::string metadata;
        try {
            m = self(ctx)->store.find(id ? id : "");
            if (m == nullptr) return 0;
            metadata = m->metadata.dump(-1, ' ', false, Json::error_handler_t::replace);
        } catch (...) {
            return 0;
        }
        const PlannerMeshView view{m->mesh.V.data(), static_cast<uint64_t>(m->mesh.V.rows()),
                                   reinterpret_cast<const int32_t*>(m->mesh.F.data()), static_cast<uint64_t>(m->mesh.F.rows())};
        sink(sinkCtx, &view, metadata.c_str());
        return 1;
    }

    static void storeAdd(void* ctx, const char* name, const PlannerMeshView* view, const char* metadataJson, void* replyCtx,
                         PlannerReplyFn reply) noexcept {
        try {
            if (view == nullptr || view->vertices == nullptr || view->triangles == nullptr) throw std::invalid_argument("no mesh");
            TriMesh mesh;
            mesh.V = Eigen::Map<const Vertices>(view->vertices, static_cast<Eigen::Index>(view->vertex_count), 3);
            mesh.F = Eigen::Map<const Triangles>(reinterpret_cast<const int*>(view->triangles),
                                                 static_cast<Eigen::Index>(view->triangle_count), 3);
            Json metadata = Json::parse(metadataJson ? metadataJson : "{}", nullptr, false);
            if (!metadata.is_object()) metadata = Json::object();
            const std::string id = self(ctx)->store.add(name ? name : "model", std::move(mesh), std::move(metadata));
            reply(replyCtx, 1, Json{{"id", id}}.dump().c_str());
        } catch (const std::exception& e) {
            std::string text = R"({"error":"the model could not be added"})";
            try {
                text = Json{{"error", e.what()}}.dump(-1, ' ', false, Json::error_handler_t::replace);
            } catch (...) {
            }
            reply(replyCtx, 0, text.c_str());
        } catch (...) {
            reply(replyCtx, 0, R"({"error":"the model could not be added"})");
        }
    }

    static int storeRemove(void* ctx, const char* id) noexcept {
        try {
            return self(ctx)->store.remove(id ? id : "") ? 1 : 0;
        } catch (...) {
            return 0;
        }
    }

    static const void* getInterface(void*, const char* id) {
        static const PlannerModelStoreV1 store{&storeList, &storeGet, &storeAdd, &storeRemove};
        return id && std::strcmp(id, PLANNER_IFACE_MODEL_STORE_V1) == 0 ? &store : nullptr;
    }
};

namespace {

struct Reply {
    bool ok = false;
    std::string json;
    static void capture(void* ctx, int ok, const char* json) noexcept {  // called from module code
        auto* r = static_cast<Reply*>(ctx);
        try {
            r->ok = ok != 0;
            r->json = json ? json : "";
        } catch (...) {  // no memory for the reply: a failed call, nothing unwinds into the module
            r->ok = false;
            r->json.clear();
        }
    }
};

}  // namespace

ModuleInstance::ModuleInstance(std::shared_ptr<ModuleLibrary> library, ModelStore& store, MainThreadQueue& mainThread,
                               LogListener log)
    : bridge_(std::make_shared<Bridge>(store, mainThread, std::move(log))), library_(std::move(library)) {
    if (!library_) throw std::invalid_argument("no module library");
    bridge_->host = PlannerHostV1{negotiatedAbiVersion(library_->entry().abi_version), bridge_.get(), &Bridge::log, &Bridge::postEvent,
                                  &Bridge::requestMainThread, &Bridge::getInterface};
    const auto& entry = library_->entry();
    const std::string who = library_->descriptor().id;
    installModuleCrashReport();
    ModuleCallScope scope(who, "create");
    try {
        instance_ = entry.create(&bridge_->host);
    } catch (const std::exception& e) {
        throw std::runtime_error("module " + who + " failed to start: " + e.what());
    } catch (...) {
        throw std::runtime_error("module " + who + " failed to start");
    }
    if (instance_ == nullptr) throw std::runtime_error("module " + who + " failed to start (create returned nothing)");
    commands_ = static_cast<const PlannerCommandsV1*>(entry.get_interface(instance_, PLANNER_IFACE_COMMANDS_V1));
    bridge_->mainIface = static_cast<const PlannerMainThreadV1*>(entry.get_interface(instance_, PLANNER_IFACE_MAIN_THREAD_V1));
    bridge_->instance = instance_;
    bridge_->moduleId = who;
    if (commands_ == nullptr) {
        entry.destroy(instance_);
        throw std::runtime_error("module " + who + " does not offer " PLANNER_IFACE_COMMANDS_V1);
    }
}

ModuleInstance::~ModuleInstance() {
    bridge_->alive = false;
    bridge_->instance = nullptr;
    ModuleCallScope scope(library_->descriptor().id, "destroy");
    library_->entry().destroy(instance_);
}

const ModuleDescriptor& ModuleInstance::descriptor() const { return library_->descriptor(); }

CallResult ModuleInstance::call(const std::string& method, const Json& args) {
    Reply reply;
    ModuleCallScope scope(library_->descriptor().id, "its command '" + method + "'");
    commands_->call(instance_, method.c_str(), args.dump().c_str(), &reply, &Reply::capture);
    CallResult result;
    result.ok = reply.ok;
    result.value = Json::parse(reply.json, nullptr, false);
    if (result.value.is_discarded()) {
        result.ok = false;
        result.value = Json{{"error", "the module replied with invalid JSON"}};
    }
    return result;
}

Json ModuleInstance::commands() {
    Reply reply;
    ModuleCallScope scope(library_->descriptor().id, "its command list");
    commands_->list(instance_, &reply, &Reply::capture);
    Json value = Json::parse(reply.json, nullptr, false);
    return value.is_array() ? value : Json::array();
}

int ModuleInstance::subscribe(EventListener listener) {
    const int token = bridge_->nextToken++;
    bridge_->listeners[token] = std::move(listener);
    return token;
}

void ModuleInstance::unsubscribe(int token) { bridge_->listeners.erase(token); }

}  // namespace planner::host
