#include "planner/sdk/host.h"

#include <stdexcept>

namespace planner::sdk {
namespace {

struct ReplyBox {
    bool ok = false;
    std::string json;
};

void captureReply(void* ctx, int ok, const char* json) {
    auto* box = static_cast<ReplyBox*>(ctx);
    box->ok = ok != 0;
    box->json = json ? json : "";
}

PlannerMeshView viewOf(const TriMesh& mesh) {
    static_assert(sizeof(int) == sizeof(int32_t), "triangle indices cross the ABI as int32");
    return PlannerMeshView{mesh.V.data(), static_cast<uint64_t>(mesh.V.rows()),
                           reinterpret_cast<const int32_t*>(mesh.F.data()), static_cast<uint64_t>(mesh.F.rows())};
}

}  // namespace

Host::Host(const PlannerHostV1* host)
    : host_(host),
      store_(host && host->get_interface
                 ? static_cast<const PlannerModelStoreV1*>(host->get_interface(host->host_ctx, PLANNER_IFACE_MODEL_STORE_V1))
                 : nullptr) {
    if (host_ == nullptr) throw std::invalid_argument("the host handed the module no services");
}

void Host::log(LogLevel level, const std::string& message) const {
    if (host_->log) host_->log(host_->host_ctx, static_cast<int>(level), message.c_str());
}

void Host::postEvent(const Json& event) const {
    if (host_->post_event) host_->post_event(host_->host_ctx, event.dump().c_str());
}

void Host::requestMainThread() const {
    if (host_->request_main_thread) host_->request_main_thread(host_->host_ctx);
}

std::vector<ModelInfo> Host::listModels() const {
    std::vector<ModelInfo> models;
    if (!store_) return models;
    ReplyBox box;
    store_->list(host_->host_ctx, &box, &captureReply);
    const Json list = Json::parse(box.json, nullptr, false);
    if (!list.is_array()) return models;
    for (const auto& item : list) {
        ModelInfo info;
        info.id = item.value("id", "");
        info.name = item.value("name", "");
        info.vertexCount = item.value("vertex_count", 0LL);
        info.triangleCount = item.value("triangle_count", 0LL);
        info.metadata = item.value("metadata", Json::object());
        models.push_back(std::move(info));
    }
    return models;
}

std::optional<Model> Host::getModel(const std::string& id) const {
    if (!store_) return std::nullopt;
    Model model;
    model.id = id;
    auto sink = [](void* ctx, const PlannerMeshView* view, const char* metadata) {
        auto* out = static_cast<Model*>(ctx);
        out->mesh.V = Eigen::Map<const Vertices>(view->vertices, static_cast<Eigen::Index>(view->vertex_count), 3);
        out->mesh.F = Eigen::Map<const Triangles>(reinterpret_cast<const int*>(view->triangles),
                                                  static_cast<Eigen::Index>(view->triangle_count), 3);
        out->metadata = Json::parse(metadata ? metadata : "{}", nullptr, false);
        if (out->metadata.is_discarded()) out->metadata = Json::object();
    };
    if (!store_->get(host_->host_ctx, id.c_str(), &model, sink)) return std::nullopt;
    return model;
}

std::string Host::addModel(const std::string& name, const TriMesh& mesh, const Json& metadata) const {
    if (!store_) throw std::runtime_error("the host has no model store");
    const PlannerMeshView view = viewOf(mesh);
    ReplyBox box;
    store_->add(host_->host_ctx, name.c_str(), &view, metadata.dump().c_str(), &box, &captureReply);
    const Json reply = Json::parse(box.json, nullptr, false);
    if (!box.ok || !reply.is_object() || !reply.contains("id")) {
        throw std::runtime_error(reply.is_object() ? reply.value("error", "the model store refused the model")
                                                   : "the model store refused the model");
    }
    return reply["id"].get<std::string>();
}

bool Host::removeModel(const std::string& id) const { return store_ && store_->remove(host_->host_ctx, id.c_str()) != 0; }

}  // namespace planner::sdk
