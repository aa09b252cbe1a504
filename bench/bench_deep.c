/*
 * bench_deep.c - deep scene graphs: the time to build a Group chain top-down
 * (each new Group added to the deepest one, the case where addChild's
 * ancestor check used to walk to the root: quadratic) and bottom-up, and to
 * animate, find in, duplicate and destroy it, at 100,000 and 1,000,000
 * levels. One run per cell (a chain is the workload). Figures only.
 */
#include "bench_util.h"

#include <m3g/m3g.h>

/* top-down: the new Group goes below the deepest */
static m3g_status build_top_down(int levels, m3g_group **out)
{
    m3g_group *top, *last;
    m3g_status st = m3g_group_create(&top);
    int i;
    if (st != M3G_OK)
        return st;
    last = top;
    for (i = 1; i <= levels && st == M3G_OK; i++) {
        m3g_group *g;
        st = m3g_group_create(&g);
        if (st != M3G_OK)
            break;
        m3g_object_set_user_id(M3G_OBJECT(g), i);
        st = m3g_group_add_child(last, M3G_NODE(g));
        m3g_object_unref(M3G_OBJECT(g));
        last = g;
    }
    *out = top;
    return st;
}

/* bottom-up: the chain so far goes below a new Group */
static m3g_status build_bottom_up(int levels, m3g_group **out)
{
    m3g_group *top;
    m3g_status st = m3g_group_create(&top);
    int i;
    for (i = 1; i <= levels && st == M3G_OK; i++) {
        m3g_group *g;
        st = m3g_group_create(&g);
        if (st != M3G_OK)
            break;
        st = m3g_group_add_child(g, M3G_NODE(top));
        m3g_object_unref(M3G_OBJECT(top));
        top = g;
    }
    *out = top;
    return st;
}

static double ms_since(int64_t t0)
{
    return (double)(bench_now_ns() - t0) / 1e6;
}

int main(int argc, char **argv)
{
    static const int depths[] = {100000, 1000000};
    bench_options o;
    int d, status = 0;
    int rc = bench_parse(argc, argv, &o, NULL, NULL);
    if (rc) {
        bench_usage(argv[0], NULL);
        return rc > 0 ? 0 : 2;
    }
    bench_install_allocator();
    printf("Group chains, ms per operation (one run each)%s\n",
           o.quick ? "  [--quick: 1,000 levels, figures are NOT meaningful]" : "");
    printf("%9s %10s %10s %9s %8s %10s %9s\n", "levels", "top-down", "bottom-up", "animate",
           "find", "duplicate", "destroy");
    for (d = 0; d < (int)(sizeof depths / sizeof depths[0]); d++) {
        int levels = o.quick ? 1000 : depths[d];
        m3g_group *chain = NULL, *up = NULL;
        m3g_object *copy = NULL, *found;
        double t_down, t_up, t_anim, t_find, t_dup, t_destroy;
        int64_t t0 = bench_now_ns();
        if (build_top_down(levels, &chain) != M3G_OK) {
            printf("top-down build failed\n");
            return 1;
        }
        t_down = ms_since(t0);
        t0 = bench_now_ns();
        if (build_bottom_up(levels, &up) != M3G_OK) {
            printf("bottom-up build failed\n");
            return 1;
        }
        t_up = ms_since(t0);
        m3g_object_unref(M3G_OBJECT(up));
        t0 = bench_now_ns();
        if (m3g_object_animate(M3G_OBJECT(chain), 0, NULL) != M3G_OK)
            status = 1;
        t_anim = ms_since(t0);
        t0 = bench_now_ns();
        if (m3g_object_find(M3G_OBJECT(chain), levels, &found) != M3G_OK)
            status = 1;
        t_find = ms_since(t0);
        if (!found || m3g_object_get_user_id(found) != levels)
            status = 1;
        t0 = bench_now_ns();
        if (m3g_object_duplicate(M3G_OBJECT(chain), &copy) != M3G_OK)
            status = 1;
        t_dup = ms_since(t0);
        m3g_object_unref(copy);
        t0 = bench_now_ns();
        m3g_object_unref(M3G_OBJECT(chain));
        t_destroy = ms_since(t0);
        printf("%9d %10.1f %10.1f %9.1f %8.1f %10.1f %9.1f\n", levels, t_down, t_up, t_anim,
               t_find, t_dup, t_destroy);
        if (o.quick)
            break;
    }
    status |= bench_report_allocator();
    return status;
}
