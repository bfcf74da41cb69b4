/* certify_series.c -- series.json of a certification (certify_series.h). */
#include "certify_series.h"

#include "json.h"
#include "sim_output.h"

void cu_cert_series_json(FILE *fp, const cu_certification *cert)
{
    cu_json j;
    cu_json_init(&j, fp, 0); /* compact: the file is for programs and charts, not for eyes */
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "format", CU_SERIES_FORMAT);
    cu_json_kv_int(&j, "format_version", CU_SERIES_FORMAT_VERSION);
    cu_json_key(&j, "scenes");
    cu_json_begin_array(&j);
    for (size_t i = 0; i < cert->n_scenes; i++) {
        const cu_cert_scene *sc = &cert->scenes[i];
        cu_json_begin_object(&j);
        cu_json_kv_int(&j, "index", (long)sc->index);
        cu_json_kv_string(&j, "id", sc->id);
        cu_json_kv_string(&j, "name", sc->scene.name);
        if (sc->sim_status == CU_OK) {
            cu_json_key(&j, "series");
            cu_series_json(&j, &sc->series, &sc->res, CU_CERT_SERIES_POINTS);
        } else {
            cu_json_kv_null(&j, "series");
        }
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);
    cu_json_end_object(&j);
    fputc('\n', fp);
}
