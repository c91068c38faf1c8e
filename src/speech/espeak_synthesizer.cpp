#include "speech/espeak_synthesizer.h"

#include <espeak-ng/speak_lib.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "speech/letter_alignment.h"
#include "speech/wav_file.h"

namespace yuz {

namespace {

// One phoneme event as the child sends it: espeak-ng's mnemonic (at most 8 bytes) and its place
// in samples and in milliseconds.
struct PhonemeEvent {
    char name[8];
    std::int32_t sample;
    std::int32_t ms;
};

// What one synthesis collects in the child; reached through espeak-ng's user_data pointer.
struct Collector {
    std::vector<std::int16_t> samples;
    std::vector<PhonemeEvent> phonemes;
};

int on_synth(short* wav, int count, espeak_EVENT* events) {
    if (!events) return 0;
    auto* c = static_cast<Collector*>(events->user_data);
    if (!c) return 0;
    if (wav && count > 0) c->samples.insert(c->samples.end(), wav, wav + count);
    for (espeak_EVENT* e = events; e->type != espeakEVENT_LIST_TERMINATED; ++e) {
        if (e->type != espeakEVENT_PHONEME) continue;
        PhonemeEvent p{};
        std::memcpy(p.name, e->id.string, sizeof(p.name));
        p.sample = e->sample;
        p.ms = e->audio_position;
        c->phonemes.push_back(p);
    }
    return 0;  // 0: go on synthesizing
}

bool program_on_path(std::string_view program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string_view rest(path);
    while (!rest.empty()) {
        const auto colon = rest.find(':');
        const std::filesystem::path dir(std::string(rest.substr(0, colon)));
        std::error_code ec;
        if (!dir.empty() && std::filesystem::is_regular_file(dir / program, ec)) return true;
        if (colon == std::string_view::npos) break;
        rest.remove_prefix(colon + 1);
    }
    return false;
}

bool write_all(int fd, const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

// The child's side: synthesize and send "status rate count samples... count events... " or
// "status message". Never returns.
[[noreturn]] void synthesize_in_child(int fd, const std::string& input, const std::string& voice,
                                      const EspeakOptions& options) {
    std::int32_t status = 0;
    auto fail = [&](const std::string& message) {
        status = 1;
        const auto size = static_cast<std::uint32_t>(message.size());
        write_all(fd, &status, sizeof status);
        write_all(fd, &size, sizeof size);
        write_all(fd, message.data(), message.size());
        ::_exit(0);
    };
    std::srand(1);  // espeak-ng's noise comes from rand(): the same in every child
    const int rate =
        espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_PHONEME_EVENTS);
    if (rate <= 0) fail("espeak-ng could not start (is espeak-ng-data installed?)");
    espeak_SetSynthCallback(on_synth);
    if (espeak_SetVoiceByName(voice.c_str()) != EE_OK)
        fail(fmt::format("espeak-ng has no voice '{}'", voice));
    espeak_SetParameter(espeakRATE, options.words_per_minute, 0);
    espeak_SetParameter(espeakPITCH, options.pitch, 0);
    espeak_SetParameter(espeakPUNCTUATION, espeakPUNCT_NONE, 0);
    Collector collector;
    if (!input.empty()) {
        const espeak_ERROR err = espeak_Synth(input.c_str(), input.size() + 1, 0, POS_CHARACTER, 0,
                                              espeakCHARS_UTF8, nullptr, &collector);
        if (err != EE_OK)
            fail(fmt::format("espeak-ng failed to synthesize (error {})", static_cast<int>(err)));
        espeak_Synchronize();
    }
    const std::int32_t rate32 = rate;
    const auto samples = static_cast<std::uint64_t>(collector.samples.size());
    const auto events = static_cast<std::uint64_t>(collector.phonemes.size());
    const bool ok = write_all(fd, &status, sizeof status) &&
                    write_all(fd, &rate32, sizeof rate32) &&
                    write_all(fd, &samples, sizeof samples) &&
                    write_all(fd, collector.samples.data(), samples * sizeof(std::int16_t)) &&
                    write_all(fd, &events, sizeof events) &&
                    write_all(fd, collector.phonemes.data(), events * sizeof(PhonemeEvent));
    ::_exit(ok ? 0 : 1);
}

// Reads exactly `size` bytes from `bytes` at `pos`, or fails.
template <typename T>
void take(const std::string& bytes, std::size_t& pos, T* out, std::size_t count = 1) {
    const std::size_t size = sizeof(T) * count;
    if (pos + size > bytes.size()) throw std::runtime_error("espeak-ng's synthesis ended early");
    std::memcpy(static_cast<void*>(out), bytes.data() + pos, size);
    pos += size;
}

}  // namespace

std::vector<std::string> installed_mbrola_turkish_voices() {
    std::vector<std::string> found;
    if (!program_on_path("mbrola")) return found;
    for (const std::string name : {"tr1", "tr2"}) {
        std::error_code ec;
        const std::filesystem::path base = "/usr/share/mbrola";
        if (std::filesystem::is_regular_file(base / name / name, ec) ||
            std::filesystem::is_regular_file(base / name, ec)) {
            found.push_back("mb-" + name);
        }
    }
    return found;
}

SynthesizedSpeech synthesize_speech(const SpokenText& text, const EspeakOptions& options) {
    std::string voice = options.voice;
    if (options.prefer_mbrola) {
        const auto mbrola = installed_mbrola_turkish_voices();
        if (!mbrola.empty()) voice = mbrola.front();
    }
    const std::string input = synthesizer_text(text);

    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw std::runtime_error("cannot create a pipe for espeak-ng");
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw std::runtime_error("cannot fork a process for espeak-ng");
    }
    if (pid == 0) {
        ::close(fds[0]);
        synthesize_in_child(fds[1], input, voice, options);
    }
    ::close(fds[1]);
    std::string bytes;
    char buffer[65536];
    while (true) {
        const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        bytes.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    int wait_status = 0;
    while (::waitpid(pid, &wait_status, 0) < 0 && errno == EINTR) {
    }

    std::size_t pos = 0;
    std::int32_t status = 0;
    take(bytes, pos, &status);
    if (status != 0) {
        std::uint32_t size = 0;
        take(bytes, pos, &size);
        std::string message(size, '\0');
        take(bytes, pos, message.data(), size);
        throw std::runtime_error(message);
    }
    SynthesizedSpeech out;
    out.voice = voice;
    std::int32_t rate = 0;
    std::uint64_t samples = 0, events = 0;
    take(bytes, pos, &rate);
    take(bytes, pos, &samples);
    out.samples.resize(samples);
    take(bytes, pos, out.samples.data(), samples);
    take(bytes, pos, &events);
    std::vector<PhonemeEvent> phonemes(events);
    take(bytes, pos, phonemes.data(), events);
    if (rate <= 0 || kTicksPerSecond % rate != 0) {
        throw std::runtime_error(
            fmt::format("espeak-ng's sample rate {} Hz is not a whole number of ticks", rate));
    }
    out.sample_rate = rate;

    const Ticks per_sample = kTicksPerSecond / rate;
    const Ticks total = static_cast<Ticks>(out.samples.size()) * per_sample;
    for (std::size_t i = 0; i < phonemes.size(); ++i) {
        const auto& e = phonemes[i];
        // Each event gives its place both in samples (exact in ticks) and in milliseconds; the
        // sample count is used unless it disagrees with the milliseconds.
        const bool sample_agrees =
            std::llabs(static_cast<long long>(e.sample) * 1000 / rate - e.ms) <= 1;
        const Ticks start =
            std::min(sample_agrees ? e.sample * per_sample : ticks_from_ms(e.ms), total);
        out.phonemes.push_back(
            TimedLabel{std::string(e.name, strnlen(e.name, sizeof e.name)), start, total, {}});
        if (i > 0) out.phonemes[i - 1].end = std::max(out.phonemes[i - 1].start, start);
    }
    return out;
}

SpeechTiming timing_from_synthesis(const SpokenText& text, const SynthesizedSpeech& speech,
                                   const std::filesystem::path& audio) {
    SpeechTiming t;
    t.source = fmt::format("espeak-ng (voice {})", speech.voice);
    t.duration = static_cast<Ticks>(speech.samples.size()) * (kTicksPerSecond / speech.sample_rate);
    t.audio = audio;
    if (text.letter_count() > 0) {
        t.letters = time_letters_from_phones(text, speech.phonemes, UnknownPhones::Extra,
                                             FileLoc{"espeak-ng", 0, 0});
    }
    return t;
}

SpeechTiming synthesize_to_wav(const SpokenText& text, const EspeakOptions& options,
                               const std::filesystem::path& wav) {
    const SynthesizedSpeech speech = synthesize_speech(text, options);
    write_wav_mono16(wav, speech.samples, speech.sample_rate);
    return timing_from_synthesis(text, speech, wav);
}

}  // namespace yuz
