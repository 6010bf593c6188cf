/* The FMI 2.0 logger callback handed to every instance the master creates.
 *
 * FMUs call it printf-style (the message is a format, the values follow), which Rust cannot
 * receive on stable. This function formats the message with vsnprintf, as FMPy's logger
 * proxy does, and passes the finished text to the Rust sink with the instance's
 * componentEnvironment (the run's message list), so that messages stay with their instance.
 * An empty message is passed on as "" and a message that cannot be formatted as its raw
 * format string, so that no call of the FMU is lost. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void *Environment;

/* Implemented in Rust (src/log.rs); never unwinds. */
extern void cosim_master_log_sink(Environment environment, int status, const char *category,
                                  const char *message);

void cosim_master_log(Environment environment, const char *instance_name, int status,
                      const char *category, const char *message, ...) {
    (void)instance_name;
    if (message == NULL) {
        cosim_master_log_sink(environment, status, category, "");
        return;
    }
    va_list args;
    va_start(args, message);
    int length = vsnprintf(NULL, 0, message, args);
    va_end(args);
    char *buffer = length >= 0 ? malloc((size_t)length + 1) : NULL;
    if (buffer == NULL) {
        cosim_master_log_sink(environment, status, category, message);
        return;
    }
    va_start(args, message);
    vsnprintf(buffer, (size_t)length + 1, message, args);
    va_end(args);
    cosim_master_log_sink(environment, status, category, buffer);
    free(buffer);
}
