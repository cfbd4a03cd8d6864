// tests/can/vm/candump_log.cpp — the candump log parser and the checks.
#include "tests/can/vm/candump_log.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace hrp2::can::logcheck {
namespace {

constexpr std::uint32_t kErrFlag = 0x20000000u, kErrBusOff = 0x40u;

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool parseLine(std::string_view l, Record& r) {
  if (l.size() < 4 || l[0] != '(') return false;
  const auto close = l.find(')');
  if (close == std::string_view::npos) return false;
  r.t = std::strtod(std::string(l.substr(1, close - 1)).c_str(), nullptr);
  std::size_t p = close + 1;
  while (p < l.size() && l[p] == ' ') ++p;
  const auto sp = l.find(' ', p);
  if (sp == std::string_view::npos) return false;
  r.iface = std::string(l.substr(p, sp - p));
  const std::string_view f = l.substr(sp + 1);
  const auto hash = f.find('#');
  if (hash == std::string_view::npos || (hash != 3 && hash != 8)) return false;
  r.extended = hash == 8;
  r.id = 0;
  for (std::size_t i = 0; i < hash; ++i) {
    const int h = hex(f[i]);
    if (h < 0) return false;
    r.id = (r.id << 4) | static_cast<std::uint32_t>(h);
  }
  std::string_view d = f.substr(hash + 1);
  while (!d.empty() && (d.back() == '\r' || d.back() == ' ')) d.remove_suffix(1);
  if (!d.empty() && (d[0] == 'R' || d[0] == 'r')) {
    r.rtr = true;
    return true;
  }
  if (d.size() % 2 != 0 || d.size() > 16) return false;
  r.len = static_cast<std::uint8_t>(d.size() / 2);
  for (std::size_t i = 0; i < r.len; ++i) {
    const int a = hex(d[2 * i]), b = hex(d[2 * i + 1]);
    if (a < 0 || b < 0) return false;
    r.data[i] = static_cast<std::uint8_t>(a * 16 + b);
  }
  return true;
}

std::uint16_t u16(const Record& r, int o) { return static_cast<std::uint16_t>(r.data[o] | (r.data[o + 1] << 8)); }
std::uint32_t u32(const Record& r, int o) {
  return static_cast<std::uint32_t>(r.data[o]) | (static_cast<std::uint32_t>(r.data[o + 1]) << 8) |
         (static_cast<std::uint32_t>(r.data[o + 2]) << 16) | (static_cast<std::uint32_t>(r.data[o + 3]) << 24);
}
bool isStd(const Record& r) { return !r.extended && !r.rtr; }
bool isSync(const Record& r) { return isStd(r) && r.id == 0x080 && r.len == 0; }
bool isNmt(const Record& r, std::uint8_t cmd) { return isStd(r) && r.id == 0 && r.len == 2 && r.data[0] == cmd && r.data[1] == 0; }
bool isSdoWrite(const Record& r, std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value) {
  if (!isStd(r) || r.id != 0x600u + node || r.len != 8 || (r.data[0] & 0xE3) != 0x23) return false;
  const int n = 4 - ((r.data[0] >> 2) & 3);
  const std::uint32_t v = u32(r, 4) & (n == 4 ? 0xFFFFFFFFu : ((1u << (8 * n)) - 1));
  return u16(r, 1) == index && r.data[3] == sub && v == value;
}
bool isSdoWriteOk(const Record& r, std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  return isStd(r) && r.id == 0x580u + node && r.len == 8 && r.data[0] == 0x60 && u16(r, 1) == index && r.data[3] == sub;
}
bool isEmcy(const Record& r) { return isStd(r) && r.id > 0x080 && r.id <= 0x0FF; }
bool isFaultMarker(const Record& r) {
  return (isEmcy(r) && r.len >= 2 && u16(r, 0) != 0) || (r.extended && (r.id & kErrFlag) != 0) || isNmt(r, 0x82);
}

Check make(std::string name, bool ok, std::string detail) { return Check{std::move(name), ok, std::move(detail)}; }

}  // namespace

std::vector<Record> parse(std::string_view text, int* bad) {
  std::vector<Record> out;
  int nbad = 0;
  std::size_t p = 0;
  while (p < text.size()) {
    std::size_t e = text.find('\n', p);
    if (e == std::string_view::npos) e = text.size();
    const std::string_view line = text.substr(p, e - p);
    Record r;
    if (!line.empty()) {
      if (parseLine(line, r)) out.push_back(std::move(r));
      else ++nbad;
    }
    p = e + 1;
  }
  if (bad != nullptr) *bad = nbad;
  return out;
}

std::string format(double t, std::string_view iface, std::uint32_t id, bool extended, const std::uint8_t* data,
                   int len) {
  char head[64];
  std::snprintf(head, sizeof head, extended ? "(%.6f) %.*s %08X#" : "(%.6f) %.*s %03X#", t,
                static_cast<int>(iface.size()), iface.data(), id);
  std::string s = head;
  for (int i = 0; i < len; ++i) {
    char b[3];
    std::snprintf(b, sizeof b, "%02X", data[i]);
    s += b;
  }
  return s + "\n";
}

std::vector<Check> check(const std::vector<Record>& log, const std::vector<BusSpec>& buses, const Expectations& e) {
  std::vector<Check> out;
  // Fault markers (any bus): an active window ends there.
  std::vector<double> markers;
  for (const Record& r : log) {
    if (isFaultMarker(r)) markers.push_back(r.t);
  }
  auto nextMarker = [&](double t) {
    for (double m : markers) {
      if (m > t) return m;
    }
    return 1e300;
  };

  for (std::size_t b = 0; b < buses.size(); ++b) {
    const BusSpec& bus = buses[b];
    const std::string tag = bus.iface + ": ";
    std::vector<const Record*> L;
    for (const Record& r : log) {
      if (r.iface == bus.iface) L.push_back(&r);
    }
    if (L.empty()) {
      out.push_back(make(tag + "frames", false, "no frame on this interface"));
      continue;
    }
    // 1. NMT reset communication is the master's first frame.
    std::size_t reset = L.size();
    for (std::size_t i = 0; i < L.size(); ++i) {
      if (isNmt(*L[i], 0x82)) {
        reset = i;
        break;
      }
    }
    bool before_clean = reset < L.size();
    for (std::size_t i = 0; i < reset && i < L.size(); ++i) {
      const std::uint32_t fn = L[i]->id & 0x780;
      if (isStd(*L[i]) && (fn == 0x600 || fn == 0x200 || L[i]->id == 0x080)) before_clean = false;
    }
    out.push_back(make(tag + "nmt-reset-communication-first", before_clean,
                       reset < L.size() ? "000#8200 at frame " + std::to_string(reset) : "no 000#8200"));
    if (reset == L.size()) continue;

    // 2. Boot-up of every node after it.
    std::string missing;
    for (std::uint8_t n : bus.nodes) {
      bool seen = false;
      for (std::size_t i = reset; i < L.size() && !seen; ++i) {
        seen = isStd(*L[i]) && L[i]->id == 0x700u + n && L[i]->len == 1 && L[i]->data[0] == 0x00;
      }
      if (!seen) missing += " " + std::to_string(n);
    }
    out.push_back(make(tag + "boot-up-of-every-node", missing.empty(), missing.empty() ? "" : "missing nodes" + missing));

    // 3./4. SDO writes: CSP mode and the PDO mapping, each acknowledged.
    struct Want {
      std::uint16_t index;
      std::uint8_t sub;
      std::uint32_t value;
      const char* what;
    };
    const Want wants[] = {{0x6060, 0, 8, "mode 8"},         {0x1600, 1, 0x60400010, "RPDO1 controlword"},
                          {0x1600, 2, 0x607A0020, "RPDO1 target"}, {0x1A00, 1, 0x60410010, "TPDO1 statusword"},
                          {0x1A00, 2, 0x60640020, "TPDO1 position"}, {0x1A01, 1, 0x606C0020, "TPDO2 velocity"}};
    std::size_t last_sdo = reset, first_start = L.size(), first_sync = L.size();
    for (std::size_t i = reset; i < L.size(); ++i) {
      if (first_start == L.size() && isNmt(*L[i], 0x01)) first_start = i;
      if (first_sync == L.size() && isSync(*L[i])) first_sync = i;
    }
    std::string sdo_missing;
    for (std::uint8_t n : bus.nodes) {
      for (const Want& w : wants) {
        bool acked = false;
        for (std::size_t i = reset; i < first_start && i < L.size() && !acked; ++i) {
          if (!isSdoWrite(*L[i], n, w.index, w.sub, w.value)) continue;
          for (std::size_t k = i + 1; k < L.size() && !acked; ++k) acked = isSdoWriteOk(*L[k], n, w.index, w.sub);
        }
        if (!acked) sdo_missing += " node " + std::to_string(n) + " " + w.what + ";";
      }
    }
    for (std::size_t i = reset; i < first_start && i < L.size(); ++i) {
      if (isStd(*L[i]) && (L[i]->id & 0x780) == 0x600) last_sdo = i;
    }
    out.push_back(make(tag + "sdo-csp-and-pdo-mapping", sdo_missing.empty(), sdo_missing));
    out.push_back(make(tag + "nmt-start-after-configuration-before-sync",
                       first_start < L.size() && first_start > last_sdo && first_start < first_sync,
                       "NMT start at " + std::to_string(first_start) + ", last SDO " + std::to_string(last_sdo) +
                           ", first SYNC " + std::to_string(first_sync)));

    // 5. Controlwords per node: 0x0006, 0x0007, 0x000F first seen in order.
    std::string cw_bad;
    for (std::uint8_t n : bus.nodes) {
      std::size_t at[3] = {L.size(), L.size(), L.size()};
      const std::uint16_t cws[3] = {0x0006, 0x0007, 0x000F};
      for (std::size_t i = 0; i < L.size(); ++i) {
        if (!isStd(*L[i]) || L[i]->id != 0x200u + n || L[i]->len != 6) continue;
        for (int k = 0; k < 3; ++k) {
          if (at[k] == L.size() && u16(*L[i], 0) == cws[k]) at[k] = i;
        }
      }
      if (!(at[0] < at[1] && at[1] < at[2] && at[2] < L.size())) cw_bad += " node " + std::to_string(n);
    }
    out.push_back(make(tag + "controlwords-shutdown-switch-on-enable", cw_bad.empty(),
                       cw_bad.empty() ? "" : "out of order or missing:" + cw_bad));

    // 6.-8. The cyclic part, counted inside active windows: a window opens
    // when the last node's controlword changes to 0x000F (enable operation)
    // and closes at the next fault marker (EMCY, error frame, NMT reset) on
    // any bus. Hold cycles after a fault keep 0x000F but open nothing.
    std::vector<double> intervals;
    int cycles = 0, rpdo_ok = 0, tpdo_ok = 0, windows = 0, syncs_in_windows = 0;
    std::map<std::uint8_t, int> t1_total, t2_total;  // answers inside windows, late or not
    std::map<std::uint8_t, int> rp, t1, t2;
    std::map<std::uint8_t, std::uint16_t> last_cw;
    std::map<std::uint8_t, bool> enabled;
    bool active = false;
    double window_end = 0;
    std::size_t prev_sync = L.size();
    auto resetCounts = [&] {
      rp.clear();
      t1.clear();
      t2.clear();
    };
    for (std::size_t i = 0; i < L.size(); ++i) {
      const Record& r = *L[i];
      if (active && r.t >= window_end) {
        active = false;
        prev_sync = L.size();
      }
      if (!isStd(r)) continue;
      const auto n = static_cast<std::uint8_t>(r.id & 0x7F);
      const std::uint32_t fn = r.id & 0x780;
      if (fn == 0x200 && r.len == 6) {
        const std::uint16_t cw = u16(r, 0);
        const auto it = last_cw.find(n);
        const bool changed_to_enable = cw == 0x000F && (it == last_cw.end() || it->second != 0x000F);
        last_cw[n] = cw;
        if (cw != 0x000F) enabled.erase(n);
        if (changed_to_enable) {
          enabled[n] = true;
          if (!active && enabled.size() == bus.nodes.size()) {
            active = true;
            ++windows;
            window_end = nextMarker(r.t);
            prev_sync = L.size();
            resetCounts();
          }
        }
        ++rp[n];
        continue;
      }
      if (fn == 0x180 && r.len == 6) {
        ++t1[n];
        if (active && syncs_in_windows > 0) ++t1_total[n];
      }
      if (fn == 0x280 && r.len == 4) {
        ++t2[n];
        if (active && syncs_in_windows > 0) ++t2_total[n];
      }
      if (!isSync(r)) continue;
      if (active) ++syncs_in_windows;
      if (active && prev_sync < L.size()) {
        ++cycles;
        intervals.push_back(r.t - L[prev_sync]->t);
        bool all_t = true, all_r = true;
        for (std::uint8_t m : bus.nodes) {
          all_t = all_t && t1[m] == 1 && t2[m] == 1;
          all_r = all_r && rp[m] == 1;
        }
        tpdo_ok += all_t ? 1 : 0;
        rpdo_ok += all_r ? 1 : 0;
      }
      prev_sync = active ? i : L.size();
      resetCounts();
    }
    char buf[200];
    if (intervals.empty()) {
      out.push_back(make(tag + "sync-at-the-period", false, "no SYNC while every node was enabled"));
    } else {
      std::vector<double> s = intervals;
      std::sort(s.begin(), s.end());
      const double med = s[s.size() / 2], p90 = s[s.size() * 9 / 10];
      const double ratio = med / e.period_s;
      std::snprintf(buf, sizeof buf, "median SYNC interval %.3f ms (%.2f x period), p90 %.3f ms, %zu intervals", 1e3 * med,
                    ratio, 1e3 * p90, s.size());
      out.push_back(make(tag + "sync-at-the-period", ratio >= e.min_period_ratio && ratio <= e.max_period_ratio, buf));
    }
    const double fr = cycles > 0 ? static_cast<double>(rpdo_ok) / cycles : 0;
    std::snprintf(buf, sizeof buf, "%d of %d active cycles (%d windows)", rpdo_ok, cycles, windows);
    out.push_back(make(tag + "one-rpdo-per-node-before-each-sync",
                       cycles >= e.min_active_cycles && fr >= e.min_answered_fraction, buf));
    // Every SYNC answered by every node (late answers count: the order on
    // the wire, not the guest's timing) ...
    int worst_answers = syncs_in_windows;
    std::uint8_t worst_node = 0;
    for (std::uint8_t m : bus.nodes) {
      const int a = std::min(t1_total[m], t2_total[m]);
      if (a < worst_answers) {
        worst_answers = a;
        worst_node = m;
      }
    }
    // (the last SYNC of a window may be answered after the window closed)
    const double fa = syncs_in_windows > 0 ? static_cast<double>(worst_answers + windows) / syncs_in_windows : 0;
    std::snprintf(buf, sizeof buf, "fewest answers: node %d, %d TPDO1+TPDO2 pairs for %d SYNCs", worst_node,
                  worst_answers, syncs_in_windows);
    out.push_back(make(tag + "tpdo1-and-tpdo2-from-every-node-for-each-sync",
                       syncs_in_windows >= e.min_active_cycles && fa >= e.min_answered_fraction, buf));
    // ... and, mostly, within the period.
    const double ft = cycles > 0 ? static_cast<double>(tpdo_ok) / cycles : 0;
    std::snprintf(buf, sizeof buf, "%d of %d active cycles (%.0f%%, want >= %.0f%%)", tpdo_ok, cycles, 100 * ft,
                  100 * e.min_in_period_fraction);
    out.push_back(make(tag + "tpdos-before-the-next-sync",
                       cycles >= e.min_active_cycles && ft >= e.min_in_period_fraction, buf));

    // 9. Heartbeats (operational) from every node.
    std::string hb_missing;
    for (std::uint8_t n : bus.nodes) {
      bool seen = false;
      for (const Record* r : L) seen = seen || (isStd(*r) && r->id == 0x700u + n && r->len == 1 && r->data[0] == 0x05);
      if (!seen) hb_missing += " " + std::to_string(n);
    }
    out.push_back(make(tag + "heartbeat-operational", hb_missing.empty(), hb_missing.empty() ? "" : "none from" + hb_missing));

    // 10. EMCY, then fault reset by SDO on every node, then a second start-up.
    if (e.emcy) {
      double emcy_t = -1;
      if (static_cast<int>(b) == e.emcy_bus) {
        for (const Record* r : L) {
          if (emcy_t < 0 && isStd(*r) && r->id == 0x080u + e.emcy_node && r->len == 8 && u16(*r, 0) == e.emcy_code) {
            emcy_t = r->t;
          }
        }
        std::snprintf(buf, sizeof buf, "EMCY %03X code 0x%04X", 0x080u + e.emcy_node, e.emcy_code);
        out.push_back(make(tag + "emcy-from-the-faulted-drive", emcy_t >= 0, buf));
      } else {
        for (const Record& r : log) {
          if (emcy_t < 0 && r.iface == buses[static_cast<std::size_t>(e.emcy_bus)].iface && isEmcy(r) &&
              u16(r, 0) == e.emcy_code) {
            emcy_t = r.t;
          }
        }
      }
      // Order on this bus (not time: stamps may tie) from the EMCY on.
      std::string no_reset;
      std::size_t reset_at = 0;
      for (std::uint8_t n : bus.nodes) {
        std::size_t at = L.size();
        for (std::size_t i = 0; i < L.size() && at == L.size(); ++i) {
          if (emcy_t >= 0 && L[i]->t >= emcy_t && isSdoWrite(*L[i], n, 0x6040, 0, 0x0080)) at = i;
        }
        if (at == L.size()) no_reset += " " + std::to_string(n);
        else reset_at = std::max(reset_at, at);
      }
      out.push_back(make(tag + "fault-reset-after-emcy", emcy_t >= 0 && no_reset.empty(),
                         no_reset.empty() ? "" : "no 0x6040 = 0x0080 to" + no_reset));
      bool restarted = false, reenabled = false;
      for (std::size_t i = reset_at + 1; no_reset.empty() && i < L.size(); ++i) {
        const Record& r = *L[i];
        restarted = restarted || isNmt(r, 0x82);
        reenabled = reenabled || (restarted && isStd(r) && (r.id & 0x780) == 0x200 && r.len == 6 && u16(r, 0) == 0x000F);
      }
      out.push_back(make(tag + "second-start-up-after-recovery", restarted && reenabled,
                         restarted ? (reenabled ? "" : "not enabled again") : "no NMT reset communication after the reset"));
    }
    // 11. Bus-off, as the kernel delivers an error frame.
    if (static_cast<int>(b) == e.bus_off_bus) {
      bool seen = false;
      for (const Record* r : L) seen = seen || (r->extended && (r->id & kErrFlag) != 0 && (r->id & kErrBusOff) != 0);
      out.push_back(make(tag + "bus-off-error-frame", seen, seen ? "" : "no CAN_ERR_BUSOFF error frame"));
    }
  }
  return out;
}

}  // namespace hrp2::can::logcheck
