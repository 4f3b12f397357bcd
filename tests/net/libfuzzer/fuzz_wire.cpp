// libFuzzer target: the wire codec. The input is cut in two pieces fed to the frame decoder
// (before and after the authentication cap change); every frame goes through the MAC check, the
// envelope decoder and the body decoder of its type. Nothing may throw or crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gaitswarm/net/auth.hpp"
#include "gaitswarm/net/frame.hpp"
#include "gaitswarm/net/message.hpp"

namespace {

using namespace gaitswarm::net;

void decode_body(const Envelope& e) {
  std::string d;
  if (e.type == Hello::kType) { Hello m; (void)decode(e, m, &d); }
  else if (e.type == Challenge::kType) { Challenge m; (void)decode(e, m, &d); }
  else if (e.type == AuthProof::kType) { AuthProof m; (void)decode(e, m, &d); }
  else if (e.type == Welcome::kType) { Welcome m; (void)decode(e, m, &d); }
  else if (e.type == Heartbeat::kType) { Heartbeat m; (void)decode(e, m, &d); }
  else if (e.type == Stop::kType) { Stop m; (void)decode(e, m, &d); }
  else if (e.type == Params::kType) { Params m; (void)decode(e, m, &d); }
  else if (e.type == Report::kType) { Report m; (void)decode(e, m, &d); }
  else if (e.type == Pool::kType) { Pool m; (void)decode(e, m, &d); }
  else if (e.type == Lbest::kType) { Lbest m; (void)decode(e, m, &d); }
  else if (e.type == Gbest::kType) { Gbest m; (void)decode(e, m, &d); }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
  FrameDecoder dec(1024);
  FrameSealer rx("fuzz-key-0123456789abcdef");
  std::string payload;
  auto drain = [&] {
    while (dec.next(payload) == FrameDecoder::Status::frame) {
      std::string sealed = payload;
      (void)rx.open(sealed);  // random frames almost never verify; must not crash either way
      Envelope e;
      if (!decode_envelope(payload, "", e)) decode_body(e);
      if (!decode_envelope(payload, "run-1", e)) decode_body(e);
    }
  };
  dec.feed(bytes.substr(0, cut));
  drain();
  dec.set_max_payload(kDefaultMaxFrame + kMacSize);
  dec.feed(bytes.substr(cut));
  drain();
  return 0;
}
