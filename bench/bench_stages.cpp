// Google Benchmark, stage by stage, on the corpus engine seen with the
// benchmark camera of issue 3 (or on LINEWORK_BENCH_INPUT, with the view
// chosen automatically).   build/bench_stages [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "commands.hpp"  // lwcli::setup_memory
#include "linework/linework.hpp"
#include "stages.hpp"

namespace {

struct Input {
    lw::Scene scene;
    lw::Camera cam;
    bool ok = false;
};

const Input& input() {
    static const Input in = [] {
        Input r;
        const char* env = std::getenv("LINEWORK_BENCH_INPUT");
        const std::string path = env ? env : LW_SHARED_DIR "/corpus/models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
        if (!std::filesystem::exists(path)) return r;
        r.scene = lw::load_gltf(path);
        lw::ViewRequest v;
        v.width = v.height = 1024;
        if (!env) {
            v.eye = lw::dvec3(1435.813, 1032.394, 1429.812);
            v.target = lw::dvec3(0, -44.465, -6);
            v.up = lw::dvec3(-0.33129, 0.88345, -0.33129);
            v.fov_deg = 18.0107;
        }
        r.cam = lw::choose_camera(r.scene, v);
        r.ok = true;
        return r;
    }();
    return in;
}

#define NEED_INPUT(state)                                                   \
    if (!input().ok) {                                                      \
        state.SkipWithError("no input: set LINEWORK_BENCH_INPUT or provide ../shared"); \
        return;                                                             \
    }

void BM_Load(benchmark::State& state) {
    NEED_INPUT(state);
    const char* env = std::getenv("LINEWORK_BENCH_INPUT");
    const std::string path = env ? env : LW_SHARED_DIR "/corpus/models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    for (auto _ : state) benchmark::DoNotOptimize(lw::load_gltf(path));
}

void BM_ProjectVertices(benchmark::State& state) {
    NEED_INPUT(state);
    std::vector<lw::dvec2> px(input().scene.positions.size());
    for (auto _ : state) {
        for (size_t i = 0; i < px.size(); ++i) px[i] = lw::to_pixel(input().cam, input().scene.positions[i]);
        benchmark::DoNotOptimize(px.data());
    }
}

void BM_Edges(benchmark::State& state) {
    NEED_INPUT(state);
    for (auto _ : state) benchmark::DoNotOptimize(lw::build_edges(input().scene, input().cam, 30.0, false, int(state.range(0))));
}

// Intersection lines (stage 3d) at the default least angle, 20 degrees.
void BM_Intersections(benchmark::State& state) {
    NEED_INPUT(state);
    const double diag = lw::scene_bounds(input().scene).diagonal();
    for (auto _ : state) {
        lw::EdgeSet edges;
        benchmark::DoNotOptimize(lw::append_intersection_edges(input().scene, diag, 20.0, false, int(state.range(0)), edges));
    }
}

// The stages before splitting, made once: edges, clipped edges, outline and occluder indexes.
struct Prepared {
    lw::EdgeSet edges;
    std::vector<lw::ClippedEdge> drawn;
    lw::Outlines outlines;
    lw::Occluders occ;
};
const Prepared& prepared() {
    static const Prepared p = [] {
        Prepared r;
        const lw::Scene& sc = input().scene;
        const double diag = lw::scene_bounds(sc).diagonal();
        r.edges = lw::build_edges(sc, input().cam, 30.0, false, 1);
        std::vector<lw::ClippedEdge> outline_segs;
        lw::clip_all(sc, input().cam, r.edges, diag, r.drawn, outline_segs);
        r.outlines = lw::index_outlines(std::move(outline_segs), input().cam, false);
        r.occ = lw::build_occluders(sc, input().cam, diag, false, 1, r.drawn.size());
        return r;
    }();
    return p;
}

void BM_TJunctions(benchmark::State& state) {
    NEED_INPUT(state);
    // The boundary edges before pairing: triangle sides met once.
    std::vector<lw::BoundaryEdge> sides, boundary;
    for (uint32_t t = 0; t < input().scene.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = input().scene.triangles[t].v[k], b = input().scene.triangles[t].v[(k + 1) % 3];
            sides.push_back({std::min(a, b), std::max(a, b), t});
        }
    std::sort(sides.begin(), sides.end(), [](const auto& x, const auto& y) {
        return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.tri < y.tri;
    });
    for (size_t i = 0; i < sides.size(); ++i) {
        const bool same_prev = i > 0 && sides[i - 1].a == sides[i].a && sides[i - 1].b == sides[i].b;
        const bool same_next = i + 1 < sides.size() && sides[i + 1].a == sides[i].a && sides[i + 1].b == sides[i].b;
        if (!same_prev && !same_next) boundary.push_back(sides[i]);
    }
    for (auto _ : state) benchmark::DoNotOptimize(lw::tjunction_partners(input().scene, boundary, int(state.range(0))));
}

void BM_OutlineIndex(benchmark::State& state) {
    NEED_INPUT(state);
    std::vector<lw::ClippedEdge> segs = prepared().outlines.segs;
    for (auto _ : state) benchmark::DoNotOptimize(lw::index_outlines(segs, input().cam, false));
}

// The occluder index as a render builds it: depth-ranked, with its world
// grid (the engine's drawn edges ask it), on 1 or 2 threads.
void BM_Occluders(benchmark::State& state) {
    NEED_INPUT(state);
    const double diag = lw::scene_bounds(input().scene).diagonal();
    const size_t drawn = prepared().drawn.size();
    for (auto _ : state)
        benchmark::DoNotOptimize(lw::build_occluders(input().scene, input().cam, diag, false, int(state.range(0)), drawn));
}

// Stage 5 alone (crossings, pierces, touch-band cuts) on every drawn edge, one thread.
void BM_Split(benchmark::State& state) {
    NEED_INPUT(state);
    const Prepared& p = prepared();
    lw::SplitScratch s;
    s.seen_outlines.reset(p.outlines.segs.size());
    s.seen_tris.reset(p.occ.item_count());
    lw::SplitCounts counts;
    for (auto _ : state)
        for (const lw::ClippedEdge& e : p.drawn)
            lw::split_edge(input().scene, input().cam, p.edges, e, p.outlines, p.occ, s, s.taus, counts);
    state.counters["edges/s"] = benchmark::Counter(double(p.drawn.size()), benchmark::Counter::kIsIterationInvariantRate);
}

// The shortcut before stage 5 alone (cover.cpp): is each drawn edge wholly
// under nearer faces? One thread, with the last face as hint.
void BM_Cover(benchmark::State& state) {
    NEED_INPUT(state);
    const Prepared& p = prepared();
    const size_t triangle_edges = lw::triangle_edge_count(p.edges);
    size_t covered = 0;
    for (auto _ : state) {
        uint32_t hint = lw::kNoHint;
        covered = 0;
        for (const lw::ClippedEdge& e : p.drawn) {
            const lw::Edge& edge = p.edges.edges[e.edge];
            covered += lw::hidden_whole(p.occ, p.edges, triangle_edges, e, e.pa + e.tau0 * (e.pb - e.pa),
                                        e.pa + e.tau1 * (e.pb - e.pa), p.edges.incident.data() + edge.first_incident,
                                        edge.incident_count, hint);
        }
        benchmark::DoNotOptimize(covered);
    }
    state.counters["edges/s"] = benchmark::Counter(double(p.drawn.size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["covered"] = double(covered);
}

// Stage 6 alone: one ray per piece of every drawn edge (pieces made once), one thread, with the last-hider hint.
void BM_Rays(benchmark::State& state) {
    NEED_INPUT(state);
    const Prepared& p = prepared();
    struct Ray {
        lw::dvec3 P;
        lw::dvec2 px;
        uint32_t edge;
    };
    std::vector<Ray> rays;
    lw::SplitScratch s;
    s.seen_outlines.reset(p.outlines.segs.size());
    s.seen_tris.reset(p.occ.item_count());
    lw::SplitCounts counts;
    for (const lw::ClippedEdge& e : p.drawn) {
        lw::split_edge(input().scene, input().cam, p.edges, e, p.outlines, p.occ, s, s.taus, counts);
        for (size_t i = 0; i + 1 < s.taus.size(); ++i) {
            const double mid = 0.5 * (s.taus[i] + s.taus[i + 1]);
            rays.push_back({lw::point_at(input().cam, e, mid), e.pa + mid * (e.pb - e.pa), e.edge});
        }
    }
    for (auto _ : state) {
        uint32_t hint = lw::kNoHint, hidden = 0;
        for (const Ray& r : rays) {
            const lw::Edge& edge = p.edges.edges[r.edge];
            hidden += lw::is_hidden(p.occ, r.P, r.px, p.edges.incident.data() + edge.first_incident,
                                    edge.incident_count, hint);
        }
        benchmark::DoNotOptimize(hidden);
    }
    state.counters["rays/s"] = benchmark::Counter(double(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Render(benchmark::State& state) {
    NEED_INPUT(state);
    lw::RenderOptions opt;
    opt.threads = int(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(lw::render(input().scene, input().cam, opt));
}

void BM_Svg(benchmark::State& state) {
    NEED_INPUT(state);
    const lw::Drawing d = lw::render(input().scene, input().cam, {});
    for (auto _ : state) benchmark::DoNotOptimize(lw::svg_document(d, {}));
}

void BM_Png(benchmark::State& state) {
    NEED_INPUT(state);
    const lw::Drawing d = lw::render(input().scene, input().cam, {});
    for (auto _ : state) benchmark::DoNotOptimize(lw::png_image(d, {}));
}

}  // namespace

BENCHMARK(BM_Load)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProjectVertices)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Edges)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Intersections)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Occluders)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TJunctions)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OutlineIndex)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Split)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cover)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Rays)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Svg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Png)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    lwcli::setup_memory();  // as the linework command has it
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
