#include <tbb/global_control.h>

#include "core/base/stack.h"
#include "studies/cli.h"

int main(int argc, char **argv) {
    // Every worker thread holds a derivation's stack (core/base/stack.h), as
    // the main thread does: where a derivation stops never depends on the
    // thread it runs on (sampling, pictures).
    tbb::global_control stack(tbb::global_control::thread_stack_size,
                              coniectura::base::kWorkerStack);
    return coniectura::studies::RunCli(argc, argv);
}
