// parallel.h — the one way synopsis splits work across cores.
//
// parallel_for(n, body) calls body(begin, end) on disjoint contiguous ranges covering [0, n), on up
// to thread_count() threads. Ranges depend only on n and the thread count, and every caller writes
// results by index, so output never depends on scheduling: the same bytes with 1 thread or many.
#pragma once

#include <functional>

namespace synopsis {

// Threads used by parallel_for: set_thread_count(n) (n <= 0 means all cores), default all cores.
void set_thread_count(int n);
int thread_count();

void parallel_for(int n, const std::function<void(int begin, int end)>& body);

}  // namespace synopsis
