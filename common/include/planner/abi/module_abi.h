/*
 * The planner module ABI, version 1.1: the whole contract between the host and a module.
 *
 * Plain C so that a module built by any compiler, at any time, against this header loads
 * into any host of the same ABI major version. A module exports exactly one symbol:
 *
 *     const PlannerModuleEntry* planner_module_entry(void);
 *
 * Everything else is reached through versioned interface ids ("planner.commands/1"):
 * a host asks for an id it knows, a module answers NULL for an id it does not implement,
 * so either side can grow without breaking the other.
 *
 * Threads. "main" is the host's main (GUI or CLI event-loop) thread. Every function says
 * who may call it. The module may run its own worker threads; from them it may call only
 * the host functions marked "any thread".
 *
 * Strings are UTF-8, NUL-terminated. JSON arguments and results are UTF-8 JSON texts.
 * A pointer handed to a callee is valid only for the duration of that call: copy it.
 */
#ifndef PLANNER_MODULE_ABI_H
#define PLANNER_MODULE_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Versions: major in the low 16 bits, minor in the high 16 (so the 1.0 header's plain `1u` reads
 * as 1.0). A minor adds only (interface ids, commands); a major may change what exists. The host
 * loads a module of its own major whatever the minor, and refuses any other major. In
 * PlannerHostV1.abi_version it hands each module the version both speak (its own major, the
 * lower minor): a module built for 1.0, which compared that field with 1u, still accepts it.
 * Minor history: 1.1 gave the field its minor. */
#define PLANNER_MODULE_ABI_MAKE_VERSION(major, minor) ((uint32_t)(major) | ((uint32_t)(minor) << 16))
#define PLANNER_MODULE_ABI_MAJOR_OF(version) ((uint32_t)(version) & 0xFFFFu)
#define PLANNER_MODULE_ABI_MINOR_OF(version) ((uint32_t)(version) >> 16)
#define PLANNER_MODULE_ABI_MAJOR 1u
#define PLANNER_MODULE_ABI_MINOR 1u
#define PLANNER_MODULE_ABI_VERSION PLANNER_MODULE_ABI_MAKE_VERSION(PLANNER_MODULE_ABI_MAJOR, PLANNER_MODULE_ABI_MINOR)
#define PLANNER_MODULE_ENTRY_SYMBOL "planner_module_entry"

/* Interface ids: the suffix is the interface's own version. */
#define PLANNER_IFACE_COMMANDS_V1 "planner.commands/1"       /* module -> host */
#define PLANNER_IFACE_MAIN_THREAD_V1 "planner.main-thread/1" /* module -> host */
#define PLANNER_IFACE_MODEL_STORE_V1 "planner.model-store/1" /* host -> module */

enum PlannerLogLevel { PLANNER_LOG_DEBUG = 0, PLANNER_LOG_INFO = 1, PLANNER_LOG_WARNING = 2, PLANNER_LOG_ERROR = 3 };

/* A triangle mesh as flat arrays: vertices[3*i + k] is coordinate k of vertex i;
 * triangles[3*t + k] is the k-th 0-based vertex index of triangle t. */
typedef struct PlannerMeshView {
    const double* vertices;
    uint64_t vertex_count;
    const int32_t* triangles;
    uint64_t triangle_count;
} PlannerMeshView;

/* Receives one reply, synchronously, before the function that was given it returns. */
typedef void (*PlannerReplyFn)(void* reply_ctx, int ok, const char* json);

/* ---------------------------------------------------------------- host side */

/* The model store: every model of the session, in decimetres. main thread only. */
typedef struct PlannerModelStoreV1 {
    /* main thread. Replies a JSON array of {id, name, vertex_count, triangle_count, metadata}. */
    void (*list)(void* host_ctx, void* reply_ctx, PlannerReplyFn reply);
    /* main thread. Calls `mesh_sink` once with the model's mesh (valid during the call) and
     * its metadata JSON, and returns 1; returns 0 if there is no such model. */
    int (*get)(void* host_ctx, const char* model_id, void* sink_ctx,
               void (*mesh_sink)(void* sink_ctx, const PlannerMeshView* mesh, const char* metadata_json));
    /* main thread. Copies `mesh` into a new model; replies {"id": ...} or an error text. */
    void (*add)(void* host_ctx, const char* name, const PlannerMeshView* mesh, const char* metadata_json,
                void* reply_ctx, PlannerReplyFn reply);
    /* main thread. Removes a model the module added; returns 1 if it existed. */
    int (*remove)(void* host_ctx, const char* model_id);
} PlannerModelStoreV1;

/* What the host hands a module at creation. Lives as long as the module instance. */
typedef struct PlannerHostV1 {
    uint32_t abi_version; /* the version host and module both speak (see above) */
    void* host_ctx;       /* first argument of every host function below */
    /* any thread. */
    void (*log)(void* host_ctx, int level, const char* message);
    /* any thread. Queues an event (a JSON object with at least "type") for the host's main
     * thread, which forwards it to the module's panel and to scripts. Never blocks. */
    void (*post_event)(void* host_ctx, const char* event_json);
    /* any thread. Asks the host to call the module's planner.main-thread/1 `on_main_thread`
     * soon on the main thread. Calls may coalesce; never blocks. */
    void (*request_main_thread)(void* host_ctx);
    /* any thread. Returns a host interface by id, or NULL. */
    const void* (*get_interface)(void* host_ctx, const char* interface_id);
} PlannerHostV1;

/* -------------------------------------------------------------- module side */

/* JSON commands: the only way panels, the CLI and tests drive a module. */
typedef struct PlannerCommandsV1 {
    /* main thread. Replies a JSON array of {name, description, args?} objects. */
    void (*list)(void* instance, void* reply_ctx, PlannerReplyFn reply);
    /* main thread. Runs `method` with `args_json` (an object); replies once with ok = 1 and a
     * JSON result, or ok = 0 and a JSON object {"error": "readable message"}. Long work is
     * started here and finished on a worker thread that reports through post_event. */
    void (*call)(void* instance, const char* method, const char* args_json, void* reply_ctx, PlannerReplyFn reply);
} PlannerCommandsV1;

typedef struct PlannerMainThreadV1 {
    /* main thread, after the module called request_main_thread. */
    void (*on_main_thread)(void* instance);
} PlannerMainThreadV1;

typedef struct PlannerModuleEntry {
    uint32_t abi_version; /* must stay the first member: PLANNER_MODULE_ABI_VERSION it was built with */
    const char* id;       /* stable, lowercase, e.g. "fat-grafting" */
    const char* name;     /* human-readable */
    const char* version;  /* the module's own version, "1.2.0" */
    const char* description;
    /* main thread. A new instance, or NULL on failure (after logging why through host->log). */
    void* (*create)(const PlannerHostV1* host);
    /* main thread. Stops the module's threads, then frees the instance. */
    void (*destroy)(void* instance);
    /* main thread. A module interface by id, or NULL. */
    const void* (*get_interface)(void* instance, const char* interface_id);
    /* Constant data, read by the host at load time: the folder of the module's HTML/JS panel,
     * relative to the library's own folder ("fat-grafting/web"), or NULL for no panel. */
    const char* panel_dir;
} PlannerModuleEntry;

typedef const PlannerModuleEntry* (*PlannerModuleEntryFn)(void);

#ifdef __cplusplus
}
#endif

#endif /* PLANNER_MODULE_ABI_H */
