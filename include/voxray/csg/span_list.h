// A short list of spans with inline storage: most rays see a few spans per operand, and a ray
// query must not allocate. A longer list moves to the heap (and stays there until destroyed).
#pragma once

#include <cstddef>
#include <memory>

#include "voxray/csg/span.h"

namespace voxray {

class SpanList {
public:
    static constexpr size_t kInline = 8;

    SpanList() {}  // the inline storage is left uninitialised: a query makes a few lists per node
    SpanList(const SpanList& o) { assign(o); }
    SpanList& operator=(const SpanList& o) {
        if (this != &o) assign(o);
        return *this;
    }

    void clear() { m_size = 0; }
    size_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    void push_back(const Span& s) {
        if (m_size == m_capacity) grow(2 * m_capacity);
        m_data[m_size++] = s;
    }
    // m_data points at the inline storage or the heap's, so indexing does not ask which.
    Span& operator[](size_t i) { return m_data[i]; }
    const Span& operator[](size_t i) const { return m_data[i]; }
    Span& back() { return m_data[m_size - 1]; }
    const Span& back() const { return m_data[m_size - 1]; }
    void pop_back() { --m_size; }

private:
    void assign(const SpanList& o) {
        if (o.m_size > m_capacity) grow(o.m_capacity);
        for (size_t i = 0; i < o.m_size; ++i) m_data[i] = o.m_data[i];
        m_size = o.m_size;
    }
    void grow(size_t capacity) {
        std::unique_ptr<Span[]> heap(new Span[capacity]);
        for (size_t i = 0; i < m_size; ++i) heap[i] = m_data[i];
        m_heap = std::move(heap);
        m_data = m_heap.get();
        m_capacity = capacity;
    }

    union Store {
        Store() {}
        Span inline_[kInline];
    } m_store;
    Span* m_data = m_store.inline_;
    size_t m_size = 0;
    size_t m_capacity = kInline;
    std::unique_ptr<Span[]> m_heap;
};

}  // namespace voxray
