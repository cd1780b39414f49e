/* A module that starts and lists fine and whose command "crash" dereferences NULL, and whose
 * command "loop" never returns: the host must say which module crashed in which command, and
 * planner-cli must survive both (it runs them in a child process). */
#include <pthread.h>
#include <string.h>
#include <unistd.h>

#define HOSTILE_ID "crashing-call"
static void hostile_create(void) {}
/* The pointer itself is volatile: a compiler that sees a store through a known null pointer may
 * drop it as undefined (gcc -O1 did, with crash() inlined), and then nothing crashes. */
static volatile int* volatile nowhere = 0;
static void* crash(void* unused) {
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
