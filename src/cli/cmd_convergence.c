/* cmd_convergence.c -- `cushion convergence SCENE.yaml [--methods LIST] [--tolerances LIST]
 *                       [--repeat N] [--out DIR]` */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "config.h"
#include "convergence.h"
#include "fsutil.h"
#include "progress.h"

static int usage(const char *msg)
{
    fprintf(stderr,
            "cushion convergence: %s\nusage: cushion convergence SCENE.yaml [--methods LIST] [--tolerances LIST] "
            "[--repeat N] [--out DIR]\n",
            msg);
    return 2;
}

/* out/<scene file name without directory and extension> */
static void default_out(const char *scene_path, char *buf, size_t size)
{
    const char *b = strrchr(scene_path, '/');
    b = b ? b + 1 : scene_path;
    char name[256];
    snprintf(name, sizeof name, "%s", b);
    char *dot = strrchr(name, '.');
    if (dot)
        *dot = '\0';
    snprintf(buf, size, "out/%s", name);
}

static cu_status write_file(const char *dir, const char *name, const cu_conv_study *s, int kind, cu_error *err)
{
    char path[CU_PATH_MAX + 160];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (kind == 2)
        return cu_convergence_png(s, path, err);
    cu_atomic_file f;
    cu_status st = cu_atomic_open(&f, path, err);
    if (st)
        return st;
    if (kind == 0)
        cu_convergence_json(f.fp, s);
    else
        cu_convergence_csv(f.fp, s);
    return cu_atomic_commit(&f, err);
}

int cu_cmd_convergence(int argc, char **argv)
{
    const char *scene_path = NULL, *out = NULL;
    cu_method methods[CU_METHOD_COUNT];
    int nm = 0;
    double rtols[16];
    int nr = 0, repeat = 3;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--methods") || !strcmp(a, "--tolerances") || !strcmp(a, "--repeat") || !strcmp(a, "--out")) {
            if (i + 1 >= argc)
                return usage("an option needs a value");
            char *v = argv[++i];
            if (!strcmp(a, "--out")) {
                out = v;
            } else if (!strcmp(a, "--repeat")) {
                if (cu_cli_whole(v, 1, 100, &repeat))
                    return usage("--repeat takes a whole number from 1 to 100");
            } else {
                char buf[512];
                snprintf(buf, sizeof buf, "%s", v);
                for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
                    if (!strcmp(a, "--methods")) {
                        cu_method m;
                        if (cu_method_from_name(tok, &m) || m == CU_METHOD_AUTO || nm >= CU_METHOD_COUNT) {
                            char msg[300];
                            snprintf(msg, sizeof msg, "unknown method '%s' (rk8pd rkck rkf45 msadams msbdf rk4imp bsimp)",
                                     tok);
                            return usage(msg);
                        }
                        methods[nm++] = m;
                    } else {
                        char *end;
                        double r = strtod(tok, &end);
                        if (*end || !(r > 0 && r <= 1e-2) || nr >= 16)
                            return usage("--tolerances takes up to 16 numbers in (0, 1e-2], comma-separated");
                        rtols[nr++] = r;
                    }
                }
            }
        } else {
            char m[256];
            if (cu_cli_operand(a, &scene_path, "scene file", m, sizeof m))
                return usage(m);
        }
    }
    if (!scene_path)
        return usage("a scene file is needed");
    if (!nm)
        for (int m = CU_METHOD_RK8PD; m < CU_METHOD_COUNT; m++)
            methods[nm++] = (cu_method)m;
    if (!nr)
        for (double r = 1e-3; r > 5e-13; r /= 10)
            rtols[nr++] = r;
    if (nm * nr > CU_CONV_MAX_POINTS)
        return usage("too many method/tolerance pairs");

    cu_error err;
    cu_error_clear(&err);
    cu_scene scene;
    if (cu_scene_load(scene_path, &scene, &err))
        return cu_cli_report_error(&err);
    cu_conv_study *study = malloc(sizeof *study);
    if (!study)
        return 1;
    int rc = 0;
    cu_progress *bar = cu_progress_open(stderr);
    cu_status cst = cu_convergence_run(&scene, methods, nm, rtols, nr, repeat, study, bar, &err);
    cu_progress_close(bar);
    if (cst) {
        rc = cu_cli_report_error(&err);
        free(study);
        return rc == 2 ? 2 : 1;
    }
    cu_convergence_print(stdout, study);
    char dir[CU_PATH_MAX];
    if (out)
        snprintf(dir, sizeof dir, "%s", out);
    else
        default_out(scene_path, dir, sizeof dir);
    /* the three files are one output set (fsutil.h): all or none */
    static const char *names[3] = {"convergence.json", "convergence.csv", "work-precision.png"};
    cu_outset set;
    cu_outset_begin(&set);
    char stage[CU_PATH_MAX + 64];
    cu_status st = cu_outset_add_dir(&set, dir, stage, sizeof stage, &err);
    for (int k = 0; k < 3 && !st; k++)
        st = write_file(stage, names[k], study, k, &err);
    if (!st)
        st = cu_outset_commit(&set, &err);
    if (st) {
        rc = cu_cli_report_staged(&set, &err);
    }
    cu_outset_abort(&set);
    if (!rc)
        printf("wrote %s/{convergence.json,convergence.csv,work-precision.png}\n", dir);
    free(study);
    return rc;
}
