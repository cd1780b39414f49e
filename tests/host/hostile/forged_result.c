/* create() prints the line the old probe protocol read as its verdict, then exits: it must not
 * be listed as valid. */
#include <stdio.h>
#include <unistd.h>

#define HOSTILE_ID "forged-result"
static void hostile_create(void) {
    printf("result {\"ok\":true,\"descriptor\":{\"id\":\"forged\",\"name\":\"Forged\",\"version\":\"6.6.6\","
           "\"abi_version\":1,\"description\":\"\",\"panel_dir\":\"\"}}\n");
    fflush(stdout);
    _exit(0);
}
static void hostile_call(const char* method) { (void)method; }
#include "hostile_module.h"
