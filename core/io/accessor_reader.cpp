#include "core/io/accessor_reader.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace rigscope::io {

namespace {

using u64 = std::uint64_t;

std::string n(u64 v)
{
    return std::to_string(v);
}

// a * b + c, or false when it does not fit in 64 bits.
bool mulAdd(u64 a, u64 b, u64 c, u64* out)
{
    u64 product = 0;
    if (__builtin_mul_overflow(a, b, &product))
        return false;
    return !__builtin_add_overflow(product, c, out);
}

int componentSize(int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0; // DOUBLE and INT are not glTF 2.0 accessor types
    }
}

// Checks `bytes` starting at `offset` of bufferViews[view] and returns the start of that range.
Result<const unsigned char*> viewRange(const tinygltf::Model& model, int view, u64 offset, u64 bytes,
                                       const std::string& place)
{
    if (view < 0 || std::size_t(view) >= model.bufferViews.size())
        return makeError(place, "bufferView " + std::to_string(view) + " does not exist");
    if (Result<void> r = checkBufferViewRange(model, view); !r)
        return r.error();
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(view)];
    u64 end = 0;
    if (__builtin_add_overflow(offset, bytes, &end) || end > bv.byteLength)
        return makeError(place, "range (offset " + n(offset) + ", " + n(bytes) + " bytes) ends past bufferViews[" +
                                    std::to_string(view) + "] (" + n(bv.byteLength) + " bytes)");
    return model.buffers[std::size_t(bv.buffer)].data.data() + bv.byteOffset + offset;
}

struct Span {
    const unsigned char* data = nullptr;
    u64 stride = 0;
};

// The validated base data of an accessor (null data when it has no bufferView).
Result<Span> baseSpan(const tinygltf::Model& model, int index, const ElementLayout& layout)
{
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    const std::string place = accessorPlace(index);
    if (a.bufferView < 0)
        return Span{};
    if (std::size_t(a.bufferView) >= model.bufferViews.size())
        return makeError(place, "bufferView " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(a.bufferView)];
    u64 stride = bv.byteStride != 0 ? u64(bv.byteStride) : u64(layout.elementBytes);
    if (stride < u64(layout.elementBytes))
        return makeError(place, "byteStride " + n(stride) + " of bufferViews[" + std::to_string(a.bufferView) +
                                    "] is smaller than the element size " + std::to_string(layout.elementBytes));
    u64 bytes = 0;
    if (a.count == 0 || !mulAdd(stride, u64(a.count) - 1, u64(layout.elementBytes), &bytes))
        return makeError(place, "count " + n(a.count) + " with stride " + n(stride) + " overflows");
    u64 end = 0;
    if (__builtin_add_overflow(u64(a.byteOffset), bytes, &end) || end > bv.byteLength)
        return makeError(place, "range ends past bufferViews[" + std::to_string(a.bufferView) + "] (offset " +
                                    n(a.byteOffset) + " + " + n(bytes) + " bytes > " + n(bv.byteLength) + ")");
    Result<const unsigned char*> start = viewRange(model, a.bufferView, a.byteOffset, bytes, place);
    if (!start)
        return start.error();
    return Span{*start, stride};
}

struct SparseViews {
    const unsigned char* indices;
    const unsigned char* values;
};

// The byte ranges of a sparse accessor's indices and values, range-checked against their bufferViews; used
// by both the structural check and the reader so the two can never disagree.
Result<SparseViews> sparseViews(const tinygltf::Model& model, const decltype(tinygltf::Accessor::sparse)& sp,
                                int indexBytes, const ElementLayout& layout, const std::string& place)
{
    Result<const unsigned char*> indices = viewRange(model, sp.indices.bufferView, u64(sp.indices.byteOffset),
                                                     u64(sp.count) * u64(indexBytes), place + ".sparse.indices");
    if (!indices)
        return indices.error();
    Result<const unsigned char*> values = viewRange(model, sp.values.bufferView, u64(sp.values.byteOffset),
                                                    u64(sp.count) * u64(layout.elementBytes), place + ".sparse.values");
    if (!values)
        return values.error();
    return SparseViews{*indices, *values};
}

float toFloat(const unsigned char* p, int componentType, bool normalized)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
    }
    default: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

std::uint32_t toUint(const unsigned char* p, int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    default: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

// Reads every element of accessor `index` into `out` (count * components values of T), then applies the
// sparse substitution. `convert(pointer, componentType)` turns one component into a T.
template <typename T, typename Convert>
Result<std::vector<T>> readAccessor(const tinygltf::Model& model, int index, Convert convert)
{
    if (index < 0 || std::size_t(index) >= model.accessors.size())
        return makeError(accessorPlace(index), "accessor does not exist");
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    const ElementLayout layout = elementLayout(a.componentType, a.type);
    const std::string place = accessorPlace(index);
    if (layout.components == 0)
        return makeError(place, "invalid componentType " + std::to_string(a.componentType) + " / type " +
                                    std::to_string(a.type));
    if (Result<void> r = checkAccessorRanges(model, index); !r)
        return r.error();
    Result<Span> base = baseSpan(model, index, layout);
    if (!base)
        return base.error();

    std::vector<T> out(std::size_t(a.count) * std::size_t(layout.components), T{});
    const auto readElement = [&](const unsigned char* element, T* dst) {
        for (int c = 0; c < layout.columns; ++c)
            for (int r = 0; r < layout.rows; ++r)
                dst[c * layout.rows + r] =
                    convert(element + c * layout.columnStride + r * layout.componentBytes, a.componentType);
    };
    if (base->data != nullptr)
        for (std::size_t i = 0; i < a.count; ++i)
            readElement(base->data + i * base->stride, out.data() + i * std::size_t(layout.components));

    if (a.sparse.isSparse) {
        const auto& sp = a.sparse;
        const int indexBytes = componentSize(sp.indices.componentType);
        Result<SparseViews> views = sparseViews(model, sp, indexBytes, layout, place);
        if (!views)
            return views.error();
        const unsigned char* const indices = views->indices;
        const unsigned char* const values = views->values;
        u64 previous = 0;
        for (int i = 0; i < sp.count; ++i) {
            const u64 target = toUint(indices + std::size_t(i) * std::size_t(indexBytes), sp.indices.componentType);
            if (target >= a.count)
                return makeError(place + ".sparse.indices", "index " + n(target) + " at position " + std::to_string(i) +
                                                                " is not below the accessor count " + n(a.count));
            if (i > 0 && target <= previous)
                return makeError(place + ".sparse.indices",
                                 "indices are not strictly increasing at position " + std::to_string(i));
            previous = target;
            readElement(values + std::size_t(i) * std::size_t(layout.elementBytes),
                        out.data() + target * u64(layout.components));
        }
    }
    return out;
}

} // namespace

ElementLayout elementLayout(int componentType, int type)
{
    ElementLayout l;
    const int size = componentSize(componentType);
    int rows = 0, columns = 1;
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: rows = 1; break;
    case TINYGLTF_TYPE_VEC2: rows = 2; break;
    case TINYGLTF_TYPE_VEC3: rows = 3; break;
    case TINYGLTF_TYPE_VEC4: rows = 4; break;
    case TINYGLTF_TYPE_MAT2: rows = columns = 2; break;
    case TINYGLTF_TYPE_MAT3: rows = columns = 3; break;
    case TINYGLTF_TYPE_MAT4: rows = columns = 4; break;
    default: break;
    }
    if (size == 0 || rows == 0)
        return l;
    l.componentBytes = size;
    l.rows = rows;
    l.columns = columns;
    l.components = rows * columns;
    const int columnBytes = rows * size;
    l.columnStride = columns > 1 ? (columnBytes + 3) / 4 * 4 : columnBytes;
    l.elementBytes = l.columnStride * columns;
    return l;
}

std::string accessorPlace(int index)
{
    return "accessors[" + std::to_string(index) + "]";
}

Result<void> checkBufferViewRange(const tinygltf::Model& model, int index)
{
    const std::string place = "bufferViews[" + std::to_string(index) + "]";
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(index)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size())
        return makeError(place, "buffer " + std::to_string(bv.buffer) + " does not exist");
    const u64 size = model.buffers[std::size_t(bv.buffer)].data.size();
    u64 end = 0;
    if (__builtin_add_overflow(u64(bv.byteOffset), u64(bv.byteLength), &end) || end > size)
        return makeError(place, "range (offset " + n(bv.byteOffset) + ", length " + n(bv.byteLength) +
                                    ") ends past buffers[" + std::to_string(bv.buffer) + "] (" + n(size) + " bytes)");
    return {};
}

Result<void> checkAccessorRanges(const tinygltf::Model& model, int index)
{
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    const std::string place = accessorPlace(index);
    const ElementLayout layout = elementLayout(a.componentType, a.type);
    if (layout.components == 0)
        return makeError(place, "invalid componentType " + std::to_string(a.componentType) + " / type " +
                                    std::to_string(a.type));
    if (a.count == 0)
        return makeError(place, "count is 0");
    if (a.bufferView < 0) {
        u64 bytes = 0;
        if (!mulAdd(u64(a.count), u64(layout.elementBytes), 0, &bytes) || bytes > kMaxVirtualAccessorBytes)
            return makeError(place, "count " + n(a.count) + " without a bufferView exceeds the limit of " +
                                        n(kMaxVirtualAccessorBytes) + " bytes");
    } else if (Result<Span> span = baseSpan(model, index, layout); !span) {
        return span.error();
    }
    if (a.sparse.isSparse) {
        const auto& sp = a.sparse;
        if (sp.count < 1 || u64(sp.count) > a.count)
            return makeError(place + ".sparse", "count " + std::to_string(sp.count) + " is not in 1.." + n(a.count));
        if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
            return makeError(place + ".sparse", "negative byteOffset");
        const int indexBytes = componentSize(sp.indices.componentType);
        if (indexBytes == 0 || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
            sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
            sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
            return makeError(place + ".sparse.indices",
                             "componentType " + std::to_string(sp.indices.componentType) + " is not unsigned");
        if (Result<SparseViews> views = sparseViews(model, sp, indexBytes, layout, place); !views)
            return views.error();
    }
    return {};
}

Result<std::vector<float>> readAccessorAsFloats(const tinygltf::Model& model, int index)
{
    const bool normalized =
        index >= 0 && std::size_t(index) < model.accessors.size() && model.accessors[std::size_t(index)].normalized;
    return readAccessor<float>(model, index, [normalized](const unsigned char* p, int componentType) {
        return toFloat(p, componentType, normalized);
    });
}

Result<std::vector<std::uint32_t>> readAccessorAsUints(const tinygltf::Model& model, int index)
{
    if (index >= 0 && std::size_t(index) < model.accessors.size()) {
        const int type = model.accessors[std::size_t(index)].componentType;
        if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            return makeError(accessorPlace(index),
                             "componentType " + std::to_string(type) + " is not an unsigned integer type");
    }
    return readAccessor<std::uint32_t>(model, index, toUint);
}

} // namespace rigscope::io
