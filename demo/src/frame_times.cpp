#include "frame_times.h"

#include <algorithm>

namespace freecut::demo {

void recordFrame(FrameTimes& times, double ms) {
    times.all.push_back(ms);
}

double medianMs(const FrameTimes& times) {
    if (times.all.empty()) return 0.0;
    std::vector<double> sorted = times.all;
    const std::size_t middle = sorted.size() / 2;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(middle), sorted.end());
    return sorted[middle];
}

double maxMs(const FrameTimes& times) {
    return times.all.empty() ? 0.0 : *std::max_element(times.all.begin(), times.all.end());
}

std::vector<float> graphWindow(const FrameTimes& times) {
    const std::size_t count = std::min(times.graphSize, times.all.size());
    std::vector<float> window;
    window.reserve(count);
    for (std::size_t i = times.all.size() - count; i < times.all.size(); ++i) {
        window.push_back(static_cast<float>(times.all[i]));
    }
    return window;
}

}  // namespace freecut::demo
