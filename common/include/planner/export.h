#pragma once
// The whole build uses hidden visibility; this marks what a shared library offers others
// (the common library's API, and nothing but the entry symbol in a module).
#define PLANNER_API __attribute__((visibility("default")))
