/* A module that starts and lists fine and whose command "crash" dereferences NULL, and whose
 * command "loop" never returns: the host must say which module crashed in which command, and
 * planner-cli must survive both (it runs them in a child process). */
#include <pthread.h>
#include <string.h>
#include <unistd.h>

#define HOSTILE_ID "crashing-call"
static void hostile_create(void) {}
static void* crash(void* unused) {
    volatile int* nowhere = (volatile int*)0;
    (void)unused;
    *nowhere = 1;
    return 0;
}
/* "crash" crashes in the call; "crash-thread" on a thread of the module's own. */
static void hostile_call(const char* method) {
    if (strcmp(method, "crash") == 0) crash(0);
    if (strcmp(method, "loop") == 0)
        for (;;) sleep(1);
    if (strcmp(method, "crash-thread") == 0) {
        pthread_t thread;
        if (pthread_create(&thread, 0, crash, 0) == 0) pthread_join(thread, 0);
    }
}
#include "hostile_module.h"
