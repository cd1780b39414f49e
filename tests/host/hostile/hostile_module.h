/* A minimal well-formed module in C, for the hostile fixtures: each defines HOSTILE_ID and the
 * hooks it misbehaves in (hostile_create, hostile_call) before including this file. */
#include <stdio.h>
#include <string.h>

#include "planner/abi/module_abi.h"

static int hostile_instance;

static void hostile_list(void* instance, void* ctx, PlannerReplyFn reply) {
    (void)instance;
    reply(ctx, 1, "[{\"name\":\"crash\"}]");
}
static void hostile_call_entry(void* instance, const char* method, const char* args, void* ctx, PlannerReplyFn reply) {
    (void)instance;
    (void)args;
    if (strcmp(method, "hello") == 0) {
        /* Answers, after printing half a JSON value on stdout: that must not reach the host's stdout. */
        fputs("{\"forged\": ", stdout);
        fflush(stdout);
        reply(ctx, 1, "{\"hello\":\"world\"}");
        return;
    }
    hostile_call(method);
    reply(ctx, 0, "{\"error\":\"unknown command\"}");
}
static const PlannerCommandsV1 hostile_commands = {hostile_list, hostile_call_entry};
static void* hostile_create_entry(const PlannerHostV1* host) {
    (void)host;
    hostile_create();
    return &hostile_instance;
}
static void hostile_destroy(void* instance) { (void)instance; }
static const void* hostile_get_interface(void* instance, const char* id) {
    (void)instance;
    return strcmp(id, PLANNER_IFACE_COMMANDS_V1) == 0 ? &hostile_commands : 0;
}

__attribute__((visibility("default"))) const PlannerModuleEntry* planner_module_entry(void) {
    static const PlannerModuleEntry entry = {PLANNER_MODULE_ABI_VERSION, HOSTILE_ID, HOSTILE_ID, "1.0.0", "",
                                             hostile_create_entry, hostile_destroy, hostile_get_interface, 0};
    return &entry;
}
