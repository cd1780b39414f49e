#include "planner/host/module_library.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "elf_check.h"
#include "module_crash_report.h"
#include "probe_protocol.h"

namespace planner::host {
namespace fs = std::filesystem;

std::vector<std::string> moduleSearchPath(const std::string& executableDir) {
    std::vector<std::string> folders{(fs::path(executableDir) / "modules").string()};
    if (const char* extra = std::getenv("PLANNER_MODULE_PATH")) {
        std::stringstream list(extra);
        std::string folder;
        while (std::getline(list, folder, ':'))
            if (!folder.empty()) folders.push_back(folder);
    }
    return folders;
}

std::vector<std::string> findModuleLibraries(const std::vector<std::string>& folders) {
    std::vector<std::string> found;
    std::set<std::string> seen;
    for (const auto& folder : folders) {
        std::error_code ec;
        if (!fs::is_directory(folder, ec)) continue;
        std::vector<std::string> here;
        for (const auto& item : fs::directory_iterator(folder, ec)) {
            const std::string name = item.path().filename().string();
            if (item.is_regular_file(ec) && name.rfind("lib", 0) == 0 && item.path().extension() == ".so")
                here.push_back(item.path().string());
        }
        std::sort(here.begin(), here.end());
        for (const auto& path : here) {
            const std::string real = fs::weakly_canonical(path, ec).string();
            if (seen.insert(real).second) found.push_back(path);
        }
    }
    return found;
}

std::string abiVersionText(unsigned version) {
    return std::to_string(PLANNER_MODULE_ABI_MAJOR_OF(version)) + "." + std::to_string(PLANNER_MODULE_ABI_MINOR_OF(version));
}

uint32_t negotiatedAbiVersion(uint32_t moduleVersion) {
    const uint32_t minor = std::min(PLANNER_MODULE_ABI_MINOR_OF(moduleVersion), PLANNER_MODULE_ABI_MINOR);
    return PLANNER_MODULE_ABI_MAKE_VERSION(PLANNER_MODULE_ABI_MAJOR, minor);
}

std::string checkEntry(const PlannerModuleEntry* entry, ModuleDescriptor& out) {
    if (entry == nullptr) return "its entry function returned no entry";
    out.abiVersion = entry->abi_version;
    // Any minor of our major loads (a minor only adds, and what it adds is asked for by id).
    if (PLANNER_MODULE_ABI_MAJOR_OF(entry->abi_version) != PLANNER_MODULE_ABI_MAJOR) {
        return "it was built for module ABI " + abiVersionText(entry->abi_version) + ", and this host (ABI " +
               abiVersionText(PLANNER_MODULE_ABI_VERSION) + ") loads modules of ABI " +
               std::to_string(PLANNER_MODULE_ABI_MAJOR) + ".x only: rebuild the module against a " +
               std::to_string(PLANNER_MODULE_ABI_MAJOR) + ".x SDK";
    }
    if (entry->id == nullptr || *entry->id == '\0') return "its entry has no module id";
    if (entry->create == nullptr || entry->destroy == nullptr || entry->get_interface == nullptr)
        return "its entry lacks create, destroy or get_interface";
    out.id = entry->id;
    out.name = entry->name ? entry->name : out.id;
    out.version = entry->version ? entry->version : "?";
    out.description = entry->description ? entry->description : "";
    if (entry->panel_dir && *entry->panel_dir) {
        const fs::path panel = fs::path(out.path).parent_path() / entry->panel_dir;
        out.panelDir = panel.string();
    }
    return {};
}

std::shared_ptr<ModuleLibrary> ModuleLibrary::open(const std::string& path, std::string& error) {
    const std::string who = fs::path(path).filename().string();
    // A PIE program is an ET_DYN file too; dlopen tells those apart itself.
    const std::string notALibrary = whyNotALoadableLibrary(path);
    if (!notALibrary.empty()) {
        error = who + " was refused: it cannot be loaded (" + notALibrary + ")";
        return nullptr;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* why = dlerror();
        std::string reason = why ? why : "unknown reason";
        // glibc's text for damaged segments of an existing file reads like a missing file.
        std::error_code ec;
        if (reason.find("No such file or directory") != std::string::npos && fs::exists(path, ec) &&
            reason.find(path) != std::string::npos)
            reason = "it is not a valid shared library: " + reason.substr(0, reason.find(": cannot open")) +
                     " has damaged ELF contents";
        error = who + " was refused: it cannot be loaded (" + reason + ")";
        return nullptr;
    }
    auto entryFn = reinterpret_cast<PlannerModuleEntryFn>(dlsym(handle, PLANNER_MODULE_ENTRY_SYMBOL));
    if (entryFn == nullptr) {
        dlclose(handle);
        error = who + " was refused: it has no '" PLANNER_MODULE_ENTRY_SYMBOL "' entry symbol (not a planner module?)";
        return nullptr;
    }
    std::shared_ptr<ModuleLibrary> library(new ModuleLibrary());
    library->handle_ = handle;
    // dladdr names the file as dlopen was given it.
    registerModuleLibrary(path);
    library->descriptor_.path = path;
    library->entry_ = entryFn();
    const std::string problem = checkEntry(library->entry_, library->descriptor_);
    if (!problem.empty()) {
        error = who + " was refused: " + problem;
        return nullptr;  // the destructor closes the handle
    }
    return library;
}

ModuleLibrary::~ModuleLibrary() {
    if (handle_) dlclose(handle_);
}

}  // namespace planner::host
