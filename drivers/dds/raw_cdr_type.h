// drivers/dds/raw_cdr_type.h — a Cyclone sertype that hands readers the bytes.
//
// Owns the one piece of Cyclone internals the link uses: a custom sertype
// (type name of an IDL type, no key, no XTypes type information, so it
// matches writers of that type by name) whose samples are the serialized
// CDR as received. Cyclone's generated types check and drop a sample that
// fails deserialisation inside the receive path, silently; reading the
// bytes ourselves lets every reader refuse a malformed, oversized or
// wrong-version message with a counted reason (message_codec.h,
// policy_codec.h) and decode straight into preallocated storage. Writers of
// this type send whatever bytes they are given: the tests' injector uses
// that to publish malformed messages.
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <cstdint>

struct ddsi_serdata;

namespace hrp2::dds {

// The sample type of a raw topic, for dds_write on a raw writer: `data`
// must hold a complete serialized sample including its 4-byte encoding
// header.
struct RawCdrSample {
  const unsigned char* data = nullptr;
  std::uint32_t size = 0;
};

// Creates (or finds) topic `topic_name` in `participant` with the raw
// sertype named `type_name` (the IDL type's full name, e.g.
// "hrp2_msgs::msg::dds_::Policy_"). Returns the topic or a negative
// dds_return_t.
dds_entity_t createRawCdrTopic(dds_entity_t participant, const char* topic_name, const char* type_name,
                               const dds_qos_t* qos);

// One taken sample: a counted reference to Cyclone's serdata. Movable only.
class RawCdrRef {
 public:
  RawCdrRef() = default;
  ~RawCdrRef() { reset(); }
  RawCdrRef(const RawCdrRef&) = delete;
  RawCdrRef& operator=(const RawCdrRef&) = delete;
  RawCdrRef(RawCdrRef&& o) noexcept : d_(o.d_) { o.d_ = nullptr; }
  RawCdrRef& operator=(RawCdrRef&& o) noexcept;

  // Bytes of the sample including the encoding header; empty for a key-only
  // (dispose/unregister) sample.
  const unsigned char* data() const noexcept;
  std::size_t size() const noexcept;
  void reset() noexcept;
  ddsi_serdata** slot() noexcept { reset(); return &d_; }

 private:
  ddsi_serdata* d_ = nullptr;
};

// Takes at most one sample from a reader (or read condition) of a raw topic.
// Returns the count taken (0 or 1) or a negative dds_return_t.
int takeRaw(dds_entity_t reader_or_condition, RawCdrRef& out, dds_sample_info_t& info);

}  // namespace hrp2::dds
