#pragma once
// render::internal::UploadStamp: remembers which contents a GL buffer holds, by the
// caller's version number, where the data lives and its element count, so per-frame data
// that did not change is not uploaded again (DrawOptions::scalarVersion, ghostVersion).
// No GL.

#include <cstddef>
#include <cstdint>

namespace render::internal {

class UploadStamp {
public:
    // True when the data at `data` (`size` elements, tagged `version`) must be uploaded:
    // version 0 (the caller does not track changes), nothing recorded yet, or any of the
    // three differs from the last call. The address counts so that two fields with
    // version counters of their own (a caller switching between them) never pass for one
    // another when their numbers happen to agree. Records the three as what the buffer
    // now holds.
    bool changed(std::uint64_t version, const void* data, std::size_t size) {
        const bool stale =
            version == 0 || !m_valid || version != m_version || data != m_data || size != m_size;
        m_valid = true;
        m_version = version;
        m_data = data;
        m_size = size;
        return stale;
    }
    // Forgets the record (the buffer was reallocated or released): the next changed() is true.
    void reset() { m_valid = false; }

private:
    bool m_valid = false;
    std::uint64_t m_version = 0;
    const void* m_data = nullptr;
    std::size_t m_size = 0;
};

}  // namespace render::internal
