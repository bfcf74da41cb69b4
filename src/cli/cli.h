/* cli.h -- the verbs of the cushion program.  Each verb is a function taking the arguments
 * after the verb name (argv[0] is the verb) and returning the exit status:
 * 0 ok, 1 a check failed, 2 bad input or usage, 3 solver failure, 4 an output could not be
 * written.  Every verb writes its outputs as one set (fsutil.h cu_outset): all or none. */
#ifndef CU_CLI_H
#define CU_CLI_H

#include <stddef.h>

#include "error.h"
#include "fsutil.h"

int cu_cmd_simulate(int argc, char **argv);
int cu_cmd_metrics(int argc, char **argv);
int cu_cmd_report(int argc, char **argv);
int cu_cmd_convergence(int argc, char **argv);
int cu_cmd_calibrate(int argc, char **argv);
int cu_cmd_certify(int argc, char **argv);
int cu_cmd_adapt(int argc, char **argv);
int cu_cmd_lookup(int argc, char **argv);
int cu_cmd_verify(int argc, char **argv);

/* An argument that is not a known option: the verb's one operand (stored in *slot), or an error
 * message in msg ("unknown option '-x'", "only one NOUN") and -1. */
int cu_cli_operand(const char *arg, const char **slot, const char *noun, char *msg, size_t size);

/* A whole-number option value in [lo, hi] into *out: digits only (strtol alone would take a
 * leading blank or sign, " 4" or "+4", and an empty string as 0); 0, or -1 when it is not one. */
int cu_cli_whole(const char *s, long lo, long hi, int *out);

/* Print an error record as "cushion: file:line:col: field 'f': message" on stderr and return
 * the exit status that goes with it (2 input, 3 solver, 4 I/O, 1 otherwise). */
int cu_cli_report_error(const cu_error *err);

/* The same for an error of a run writing into an output set: the staged paths in the message
 * are replaced by the final ones first. */
int cu_cli_report_staged(const cu_outset *set, cu_error *err);

#endif
