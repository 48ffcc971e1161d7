// Google Benchmark, stage by stage, on the corpus engine seen with the
// benchmark camera of issue 3 (or on LINEWORK_BENCH_INPUT, with the view
// chosen automatically).   build/bench_stages [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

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

void BM_Occluders(benchmark::State& state) {
    NEED_INPUT(state);
    const double diag = lw::scene_bounds(input().scene).diagonal();
    for (auto _ : state)
        benchmark::DoNotOptimize(lw::build_occluders(input().scene, input().cam, diag, false, int(state.range(0))));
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
BENCHMARK(BM_Occluders)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Svg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Png)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
