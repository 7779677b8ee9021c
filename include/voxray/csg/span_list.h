// A short list of spans with inline storage: most rays see a few spans per operand, and a ray
// query must not allocate.
#pragma once

#include <vector>

#include "voxray/csg/span.h"

namespace voxray {

class SpanList {
public:
    static constexpr int kInline = 8;

    SpanList() {}  // the inline storage is left uninitialised: a query makes a few lists per node
    SpanList(const SpanList& o) { *this = o; }
    SpanList& operator=(const SpanList& o) {
        if (this == &o) return *this;
        m_size = o.m_size;
        for (size_t i = 0; i < m_size && i < kInline; ++i) m_store.inline_[i] = o.m_store.inline_[i];
        m_overflow = o.m_overflow;
        return *this;
    }

    void clear() { m_size = 0; m_overflow.clear(); }
    size_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    void push_back(const Span& s) {
        if (m_size < kInline) m_store.inline_[m_size] = s;
        else m_overflow.push_back(s);
        ++m_size;
    }
    Span& operator[](size_t i) { return i < kInline ? m_store.inline_[i] : m_overflow[i - kInline]; }
    const Span& operator[](size_t i) const { return i < kInline ? m_store.inline_[i] : m_overflow[i - kInline]; }
    Span& back() { return (*this)[m_size - 1]; }
    const Span& back() const { return (*this)[m_size - 1]; }
    void pop_back() {
        if (m_size > kInline) m_overflow.pop_back();
        --m_size;
    }

private:
    union Store {
        Store() {}
        Span inline_[kInline];
    } m_store;
    std::vector<Span> m_overflow;
    size_t m_size = 0;
};

}  // namespace voxray
