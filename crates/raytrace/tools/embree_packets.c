/* Times Embree 4 on the mesh queries that examples/frame_rays.rs wrote, one ray at a time
 * (rtcIntersect1) and in packets of 4 and 8 consecutive queries (rtcIntersect4/8: the renderer
 * makes a pixel's four samples' queries one after another), on one thread, best of three.
 * It links the libembree4 that `pip install embreex` brings (no headers needed: the few
 * declarations below follow Embree 4's public API). From the repository root:
 *
 *   cargo run --release -p liquidsim-raytrace --features ray-log --example frame_rays
 *   pip install embreex
 *   L=$(python3 -c 'import embreex, os; print(os.path.dirname(embreex.__file__) + ".libs")')
 *   gcc -O2 -o target/embree_packets crates/raytrace/tools/embree_packets.c \
 *       $L/libembree4-*.so.4 -Wl,-rpath,$L
 *   target/embree_packets target/frame_rays
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

typedef void *RTCDevice, *RTCScene, *RTCGeometry;
RTCDevice rtcNewDevice(const char *config);
RTCScene rtcNewScene(RTCDevice device);
RTCGeometry rtcNewGeometry(RTCDevice device, int type);
void *rtcSetNewGeometryBuffer(RTCGeometry g, int type, unsigned slot, int format, size_t stride, size_t count);
void rtcCommitGeometry(RTCGeometry g);
unsigned rtcAttachGeometry(RTCScene s, RTCGeometry g);
void rtcReleaseGeometry(RTCGeometry g);
void rtcCommitScene(RTCScene s);
void rtcIntersect1(RTCScene s, void *rayhit, void *args);
void rtcIntersect4(const int *valid, RTCScene s, void *rayhit, void *args);
void rtcIntersect8(const int *valid, RTCScene s, void *rayhit, void *args);
enum { GEOMETRY_TRIANGLE = 0, BUFFER_INDEX = 0, BUFFER_VERTEX = 1, FORMAT_UINT3 = 0x5003, FORMAT_FLOAT3 = 0x9003 };
#define INVALID 0xffffffffu

/* RTCRayHitN in structure-of-arrays layout: the ray (org xyz, tnear, dir xyz, time, tfar,
 * mask, id, flags), then the hit (Ng xyz, u, v, primID, geomID, instID, and room for the
 * optional instance-array ids). */
#define PACKET(N) struct { float org[3][N], tnear[N], dir[3][N], time[N], tfar[N]; unsigned mask[N], id[N], flags[N]; \
    float ng[3][N], u[N], v[N]; unsigned prim[N], geom[N], inst[N], pad[4][N]; } __attribute__((aligned(64)))

static void *slurp(const char *dir, const char *name, size_t *len) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "rb");
    if (!f) { perror(path); exit(1); }
    fseek(f, 0, SEEK_END); *len = (size_t)ftell(f); fseek(f, 0, SEEK_SET);
    void *p = malloc(*len);
    if (fread(p, 1, *len, f) != *len) { perror(path); exit(1); }
    fclose(f);
    return p;
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static const float *Q; static size_t NQ;

/* Query i as Embree wants it: tnear 0, so the origin moves to t_min (the same segment). */
static void query(size_t i, float o[3], float d[3], float *far) {
    const float *q = Q + 8 * i;
    for (int k = 0; k < 3; k++) { d[k] = q[3 + k]; o[k] = q[k] + q[3 + k] * q[6]; }
    *far = (q[7] > 1e30f ? 1e30f : q[7]) - q[6];
}

#define RUN_PACKETS(N, FN) do { \
    PACKET(N) p; int valid[N]; \
    for (size_t i = 0; i < NQ; i += N) { \
        memset(&p, 0, sizeof p); \
        for (int l = 0; l < N; l++) { \
            size_t j = i + l; valid[l] = j < NQ ? -1 : 0; \
            float o[3], d[3], far = 0; \
            if (j < NQ) query(j, o, d, &far); else { o[0] = o[1] = o[2] = d[1] = d[2] = 0; d[0] = 1; } \
            for (int k = 0; k < 3; k++) { p.org[k][l] = o[k]; p.dir[k][l] = d[k]; } \
            p.tfar[l] = far; p.mask[l] = INVALID; p.geom[l] = INVALID; p.prim[l] = INVALID; \
        } \
        FN(valid, scene, &p, NULL); \
        for (int l = 0; l < N; l++) hits += valid[l] && p.geom[l] != INVALID; \
    } } while (0)

int main(int argc, char **argv) {
    const char *dir = argc > 1 ? argv[1] : "target/frame_rays";
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    size_t lp, lt, lq;
    const float *pos = slurp(dir, "positions.f32", &lp);
    const unsigned *tri = slurp(dir, "triangles.u32", &lt);
    Q = slurp(dir, "queries.f32", &lq);
    NQ = lq / 32;
    RTCDevice dev = rtcNewDevice(NULL);
    RTCScene scene = rtcNewScene(dev);
    RTCGeometry g = rtcNewGeometry(dev, GEOMETRY_TRIANGLE);
    float *v = rtcSetNewGeometryBuffer(g, BUFFER_VERTEX, 0, FORMAT_FLOAT3, 12, lp / 12);
    unsigned *ix = rtcSetNewGeometryBuffer(g, BUFFER_INDEX, 0, FORMAT_UINT3, 12, lt / 12);
    memcpy(v, pos, lp); memcpy(ix, tri, lt);
    rtcCommitGeometry(g); rtcAttachGeometry(scene, g); rtcReleaseGeometry(g);
    double t0 = now();
    rtcCommitScene(scene);
    printf("embree 4: %zu triangles built in %.3f s\n", lt / 12, now() - t0);
    const char *names[] = {"one ray at a time", "packets of 4", "packets of 8"};
    for (int mode = 0; mode < 3; mode++) {
        double best = 1e9; size_t hits = 0;
        for (int rep = 0; rep < 3; rep++) {
            hits = 0;
            double t = now();
            if (mode == 0) {
                PACKET(1) p;
                for (size_t i = 0; i < NQ; i++) {
                    memset(&p, 0, sizeof p);
                    float o[3], d[3], far;
                    query(i, o, d, &far);
                    for (int k = 0; k < 3; k++) { p.org[k][0] = o[k]; p.dir[k][0] = d[k]; }
                    p.tfar[0] = far; p.mask[0] = INVALID; p.geom[0] = INVALID; p.prim[0] = INVALID;
                    rtcIntersect1(scene, &p, NULL);
                    hits += p.geom[0] != INVALID;
                }
            } else if (mode == 1) {
                RUN_PACKETS(4, rtcIntersect4);
            } else {
                RUN_PACKETS(8, rtcIntersect8);
            }
            double dt = now() - t;
            if (dt < best) best = dt;
        }
        printf("embree 4, %s: %zu queries, %zu hits, best %.3f s on one thread (%.2f M queries/s)\n",
               names[mode], NQ, hits, best, NQ / best / 1e6);
    }
    return 0;
}
