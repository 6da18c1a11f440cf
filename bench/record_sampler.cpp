#include "bench/record_sampler.h"

#include "bench/run_integration.h"
#include "loads/butterworth.h"

namespace forkbench {

using namespace SimTK;

RecordSampler::RecordSampler(const ForkliftModel& model, const State& atRest, std::size_t samples,
                             double lastSample_s, TimeStepper& stepper, Integrator& integ, long maxSteps)
    : model_(model), sensors_(model, atRest), loads_(model),
      steps_(model.system(), stepper, integ, lastSample_s, maxSteps) {
    sensors_.addChannels(rawChannels_);
    loads_.addChannels(rawLoads_);
    for (TimeHistory* h : {&rawChannels_, &rawLoads_}) {  // no reallocation while recording
        h->time_s.reserve(samples);
        for (Channel& c : h->channels) c.values.reserve(samples);
    }
}

const State& RecordSampler::sampleAt(double t) {
    const State& sample = steps_.stateAt(t);
    const std::vector<TyreContactSample> contacts = model_.contacts().calcContacts(sample);
    checkSane(model_, sample, contacts);
    rawChannels_.time_s.push_back(t);
    rawLoads_.time_s.push_back(t);
    sensors_.appendSample(sample, rawChannels_);
    loads_.appendSample(sample, contacts, rawLoads_);
    return sample;
}

void RecordSampler::finish(std::size_t first, std::size_t count, double fs, double lowpass_hz, int order,
                           TimeHistory& channels, TimeHistory& loads) const {
    channels = window(lowpassZeroPhase(rawChannels_, lowpass_hz, order), first, count, fs);
    loads = window(rawLoads_, first, count, fs);
}

}  // namespace forkbench
