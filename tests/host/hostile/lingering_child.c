/* create() starts a process that keeps the probe's pipes open and records its pid in
 * $PLANNER_FIXTURE_PID_FILE; with PLANNER_FIXTURE_HANG=1 create() then never returns. The probe
 * must neither wait for that process nor leave it running. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#define HOSTILE_ID "lingering-child"
static void hostile_create(void) {
    static int started = 0;
    if (!started) {
        started = 1;
        const pid_t pid = fork();
        if (pid == 0) {
            sleep(120);
            _exit(0);
        }
        const char* file = getenv("PLANNER_FIXTURE_PID_FILE");
        if (file && pid > 0) {
            FILE* f = fopen(file, "w");
            if (f) {
                fprintf(f, "%d\n", (int)pid);
                fclose(f);
            }
        }
    }
    const char* hang = getenv("PLANNER_FIXTURE_HANG");
    if (hang && hang[0] == '1')
        for (;;) pause();
}
static void hostile_call(const char* method) { (void)method; }
#include "hostile_module.h"
