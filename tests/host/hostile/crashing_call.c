/* A module that starts and lists fine and whose command "crash" dereferences NULL: the host
 * cannot contain that, but must say which module crashed in which command. */
#include <string.h>

#define HOSTILE_ID "crashing-call"
static void hostile_create(void) {}
static void hostile_call(const char* method) {
    if (strcmp(method, "crash") == 0) {
        volatile int* nowhere = (volatile int*)0;
        *nowhere = 1;
    }
}
#include "hostile_module.h"
