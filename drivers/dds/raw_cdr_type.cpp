// drivers/dds/raw_cdr_type.cpp — the raw-bytes sertype and serdata.
//
// The serdata keeps one contiguous copy of the serialized sample (encoding
// header included). from_ser (network) and from_ser_iov (in-process delivery
// from a writer of another sertype, i.e. the generated one) copy bytes;
// from_sample (a raw writer) copies the caller's bytes. Nothing is checked
// here: the codecs do that where the reason can be counted.
#include "drivers/dds/raw_cdr_type.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>
#pragma GCC diagnostic pop

namespace hrp2::dds {
namespace {

struct RawSerdata {
  ddsi_serdata c;          // must be first: Cyclone sees a ddsi_serdata*
  std::uint32_t size = 0;  // serialized size incl. header
  unsigned char* bytes = nullptr;
};

struct RawSertype {
  ddsi_sertype c;  // must be first
};

RawSerdata* asRaw(ddsi_serdata* d) { return reinterpret_cast<RawSerdata*>(d); }
const RawSerdata* asRaw(const ddsi_serdata* d) { return reinterpret_cast<const RawSerdata*>(d); }

RawSerdata* newSerdata(const ddsi_sertype* type, ddsi_serdata_kind kind, std::size_t size) {
  if (size > UINT32_MAX) return nullptr;
  auto* d = new (std::nothrow) RawSerdata;
  if (d == nullptr) return nullptr;
  ddsi_serdata_init(&d->c, type, kind);
  d->c.hash = type->serdata_basehash;  // keyless: every sample is the one instance
  d->size = static_cast<std::uint32_t>(size);
  if (size > 0) {
    d->bytes = static_cast<unsigned char*>(std::malloc(size));
    if (d->bytes == nullptr) {
      delete d;
      return nullptr;
    }
  }
  return d;
}

// --- serdata ops ---
bool sdEqkey(const ddsi_serdata*, const ddsi_serdata*) { return true; }  // keyless
std::uint32_t sdSize(const ddsi_serdata* d) { return asRaw(d)->size; }
void sdFree(ddsi_serdata* d) {
  RawSerdata* r = asRaw(d);
  std::free(r->bytes);
  delete r;
}

ddsi_serdata* sdFromSer(const ddsi_sertype* type, ddsi_serdata_kind kind, const nn_rdata* fragchain,
                        std::size_t size) {
  RawSerdata* d = newSerdata(type, kind, size);
  if (d == nullptr) return nullptr;
  // Fragments are in order and may overlap; copy each new byte once.
  std::uint32_t off = 0;
  while (fragchain != nullptr) {
    if (fragchain->maxp1 > off) {
      const unsigned char* payload = NN_RMSG_PAYLOADOFF(fragchain->rmsg, NN_RDATA_PAYLOAD_OFF(fragchain));
      const std::uint32_t end = fragchain->maxp1 > d->size ? d->size : fragchain->maxp1;
      if (end > off) std::memcpy(d->bytes + off, payload + (off - fragchain->min), end - off);
      off = fragchain->maxp1;
    }
    fragchain = fragchain->nextfrag;
  }
  return &d->c;
}

ddsi_serdata* sdFromSerIov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                           const ddsrt_iovec_t* iov, std::size_t size) {
  RawSerdata* d = newSerdata(type, kind, size);
  if (d == nullptr) return nullptr;
  std::size_t off = 0;
  for (ddsrt_msg_iovlen_t i = 0; i < niov && off < size; ++i) {
    std::size_t n = iov[i].iov_len;
    if (n > size - off) n = size - off;
    std::memcpy(d->bytes + off, iov[i].iov_base, n);
    off += n;
  }
  return &d->c;
}

ddsi_serdata* sdFromKeyhash(const ddsi_sertype* type, const ddsi_keyhash*) {
  RawSerdata* d = newSerdata(type, SDK_KEY, 0);
  return d != nullptr ? &d->c : nullptr;
}

ddsi_serdata* sdFromSample(const ddsi_sertype* type, ddsi_serdata_kind kind, const void* sample) {
  const auto* s = static_cast<const RawCdrSample*>(sample);
  const std::size_t n = (kind == SDK_DATA && s != nullptr) ? s->size : 0;
  RawSerdata* d = newSerdata(type, kind, n);
  if (d == nullptr) return nullptr;
  if (n > 0) std::memcpy(d->bytes, s->data, n);
  return &d->c;
}

void sdToSer(const ddsi_serdata* d, std::size_t off, std::size_t sz, void* buf) {
  const RawSerdata* r = asRaw(d);
  // The protocol may ask for up to 3 padding bytes past the end: zero them.
  std::size_t avail = off < r->size ? r->size - off : 0;
  if (avail > sz) avail = sz;
  if (avail > 0) std::memcpy(buf, r->bytes + off, avail);
  if (sz > avail) std::memset(static_cast<unsigned char*>(buf) + avail, 0, sz - avail);
}

ddsi_serdata* sdToSerRef(const ddsi_serdata* d, std::size_t off, std::size_t sz, ddsrt_iovec_t* ref) {
  const RawSerdata* r = asRaw(d);
  ref->iov_base = r->bytes + off;
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void sdToSerUnref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }

bool sdToSample(const ddsi_serdata* d, void* sample, void**, void*) {
  // Points into the serdata: only valid while the caller holds a reference
  // (the link reads with dds_takecdr and never takes raw samples this way).
  auto* s = static_cast<RawCdrSample*>(sample);
  const RawSerdata* r = asRaw(d);
  s->data = r->bytes;
  s->size = r->size;
  return true;
}

ddsi_serdata* sdToUntyped(const ddsi_serdata* d) {
  RawSerdata* u = newSerdata(d->type, SDK_KEY, 0);
  if (u == nullptr) return nullptr;
  u->c.type = nullptr;
  return &u->c;
}

bool sdUntypedToSample(const ddsi_sertype*, const ddsi_serdata*, void* sample, void**, void*) {
  auto* s = static_cast<RawCdrSample*>(sample);
  s->data = nullptr;
  s->size = 0;
  return true;
}

std::size_t sdPrint(const ddsi_sertype*, const ddsi_serdata* d, char* buf, std::size_t size) {
  const int n = std::snprintf(buf, size, "raw-cdr(%u bytes)", static_cast<unsigned>(asRaw(d)->size));
  return n < 0 ? 0 : static_cast<std::size_t>(n);
}

void sdGetKeyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) { std::memset(buf, 0, sizeof(*buf)); }

const ddsi_serdata_ops kSerdataOps = {
    sdEqkey,      sdSize,          sdFromSer, sdFromSerIov, sdFromKeyhash,     sdFromSample,
    sdToSer,      sdToSerRef,      sdToSerUnref, sdToSample, sdToUntyped,     sdUntypedToSample,
    sdFree,       sdPrint,         sdGetKeyhash,
#ifdef DDS_HAS_SHM
    nullptr,      nullptr,
#endif
};

// --- sertype ops ---
void stFree(ddsi_sertype* t) {
  ddsi_sertype_fini(t);
  delete reinterpret_cast<RawSertype*>(t);
}
void stZeroSamples(const ddsi_sertype*, void* samples, std::size_t count) {
  auto* s = static_cast<RawCdrSample*>(samples);
  for (std::size_t i = 0; i < count; ++i) s[i] = RawCdrSample{};
}
void stReallocSamples(void** ptrs, const ddsi_sertype*, void* old, std::size_t oldcount, std::size_t count) {
  auto* p = static_cast<RawCdrSample*>(std::realloc(old, count * sizeof(RawCdrSample)));
  if (p == nullptr) return;
  for (std::size_t i = oldcount; i < count; ++i) p[i] = RawCdrSample{};
  for (std::size_t i = 0; i < count; ++i) ptrs[i] = p + i;
}
void stFreeSamples(const ddsi_sertype*, void** ptrs, std::size_t, dds_free_op_t op) {
  if ((op & DDS_FREE_ALL_BIT) != 0) std::free(ptrs[0]);
}
bool stEqual(const ddsi_sertype*, const ddsi_sertype*) { return true; }  // same name and ops
std::uint32_t stHash(const ddsi_sertype*) { return 0x68727032u; }

const ddsi_sertype_ops kSertypeOps = {
    ddsi_sertype_v0, nullptr, stFree, stZeroSamples, stReallocSamples, stFreeSamples, stEqual, stHash,
    nullptr,  // type_id: none, so matching is by type name
    nullptr,  // type_map
    nullptr,  // type_info
    nullptr,  // derive_sertype
    nullptr,  // get_serialized_size (loans / shared memory only)
    nullptr,  // serialize_into
};

}  // namespace

dds_entity_t createRawCdrTopic(dds_entity_t participant, const char* topic_name, const char* type_name,
                               const dds_qos_t* qos) {
  auto* st = new RawSertype;
  ddsi_sertype_init_flags(&st->c, type_name, &kSertypeOps, &kSerdataOps, DDSI_SERTYPE_FLAG_TOPICKIND_NO_KEY);
  st->c.allowed_data_representation = DDS_DATA_REPRESENTATION_FLAG_XCDR1 | DDS_DATA_REPRESENTATION_FLAG_XCDR2;
  ddsi_sertype* stp = &st->c;
  const dds_entity_t tp = dds_create_topic_sertype(participant, topic_name, &stp, qos, nullptr, nullptr);
  if (tp < 0) ddsi_sertype_unref(&st->c);
  return tp;
}

RawCdrRef& RawCdrRef::operator=(RawCdrRef&& o) noexcept {
  if (this != &o) {
    reset();
    d_ = o.d_;
    o.d_ = nullptr;
  }
  return *this;
}

const unsigned char* RawCdrRef::data() const noexcept {
  return d_ != nullptr && d_->kind == SDK_DATA ? asRaw(d_)->bytes : nullptr;
}
std::size_t RawCdrRef::size() const noexcept { return d_ != nullptr && d_->kind == SDK_DATA ? asRaw(d_)->size : 0; }
void RawCdrRef::reset() noexcept {
  if (d_ != nullptr) ddsi_serdata_unref(d_);
  d_ = nullptr;
}

int takeRaw(dds_entity_t reader_or_condition, RawCdrRef& out, dds_sample_info_t& info) {
  return dds_takecdr(reader_or_condition, out.slot(), 1, &info, DDS_ANY_STATE);
}

}  // namespace hrp2::dds
