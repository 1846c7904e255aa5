#include "snake_dc/hal/hebi_lookup.hpp"

#include <hebi.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace snake_dc::hal {
namespace {

/// The host's network interfaces HEBI's lookup would use: up, not loopback, with an IPv4 address.
std::vector<std::string> hebi_lookup_interfaces() {
  std::vector<std::string> names;
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) return names;
  for (const ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    if (!(a->ifa_flags & IFF_UP) || (a->ifa_flags & IFF_LOOPBACK)) continue;
    if (std::find(names.begin(), names.end(), a->ifa_name) == names.end()) names.emplace_back(a->ifa_name);
  }
  ::freeifaddrs(list);
  return names;
}

}  // namespace

std::string hebi_lookup_unavailable_reason() {
  if (!hebi_lookup_interfaces().empty()) return "";
  return "no network interface besides loopback is up with an IPv4 address: HEBI's lookup finds modules "
         "through one (and libhebi 2.0.0 crashes without one); connect the robot's network and bring its "
         "interface up";
}

namespace {

std::string entry_string(HebiLookupEntryListPtr list, std::size_t i,
                         HebiStatusCode (*get)(HebiLookupEntryListPtr, size_t, char*, size_t*)) {
  std::size_t length = 0;
  if (get(list, i, nullptr, &length) != HebiStatusSuccess || length == 0) return "";
  std::string text(length, '\0');
  if (get(list, i, text.data(), &length) != HebiStatusSuccess) return "";
  text.resize(length > 0 ? length - 1 : 0);  // the length counts the terminating NUL
  return text;
}

}  // namespace

std::vector<HebiModuleEntry> hebi_lookup(double timeout_s) {
  const std::string reason = hebi_lookup_unavailable_reason();
  if (!reason.empty()) throw std::runtime_error(reason);
  HebiLookupPtr lookup = hebiLookupCreate(nullptr, 0);
  if (!lookup) throw std::runtime_error("HEBI's lookup could not start");
  std::this_thread::sleep_for(std::chrono::duration<double>(timeout_s));  // modules answer its broadcasts
  auto found = hebi_lookup_entries(lookup);
  hebiLookupRelease(lookup);
  return found;
}

std::vector<HebiModuleEntry> hebi_lookup_entries(HebiLookupPtr lookup) {
  std::vector<HebiModuleEntry> found;
  HebiLookupEntryListPtr list = hebiCreateLookupEntryList(lookup);
  for (std::size_t i = 0; list && i < hebiLookupEntryListGetSize(list); ++i) {
    HebiModuleEntry e;
    e.family = entry_string(list, i, hebiLookupEntryListGetFamily);
    e.name = entry_string(list, i, hebiLookupEntryListGetName);
    HebiMacAddress mac{};
    if (hebiLookupEntryListGetMacAddress(list, i, &mac) == HebiStatusSuccess) {
      char text[18];
      std::snprintf(text, sizeof(text), "%02x:%02x:%02x:%02x:%02x:%02x", mac.bytes_[0], mac.bytes_[1], mac.bytes_[2],
                    mac.bytes_[3], mac.bytes_[4], mac.bytes_[5]);
      e.mac = text;
    }
    found.push_back(std::move(e));
  }
  if (list) hebiLookupEntryListRelease(list);
  return found;
}

}  // namespace snake_dc::hal
