#include "evmc/core/orientation.h"

#include <algorithm>
#include <stdexcept>

namespace evmc::core {

Orientation Orientation::quarterTurn(Axis axis, int sign)
{
    // Columns are the images of the basis vectors under u -> s * (a x u).
    Orientation r;
    const Vec3i a = unit(axis);
    for (int k = 0; k < 3; ++k) {
        Vec3i e;
        e[k] = 1;
        Vec3i img = (k == axisIndex(axis)) ? e : cross(a, e) * sign;
        for (int row = 0; row < 3; ++row) r.m_[row * 3 + k] = static_cast<signed char>(img[row]);
    }
    return r;
}

const std::array<Orientation, 24>& Orientation::all()
{
    static const std::array<Orientation, 24> list = [] {
        std::array<Orientation, 24> out{};
        int n = 0;
        const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
        for (const auto& p : perms) {
            for (int signs = 0; signs < 8; ++signs) {
                Orientation o;
                o.m_.fill(0);
                for (int col = 0; col < 3; ++col)
                    o.m_[p[col] * 3 + col] = static_cast<signed char>((signs >> col) & 1 ? -1 : 1);
                if (o.isProperRotation()) out[n++] = o;
            }
        }
        return out;
    }();
    return list;
}

Orientation Orientation::fromIndex(int index)
{
    if (index < 0 || index >= 24) throw std::out_of_range("orientation index");
    return all()[index];
}

int Orientation::index() const
{
    const auto& list = all();
    return static_cast<int>(std::find(list.begin(), list.end(), *this) - list.begin());
}

std::string Orientation::toString() const
{
    std::string s;
    for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) {
            const int v = m_[row * 3 + col];
            if (v != 0) {
                s += v > 0 ? '+' : '-';
                s += "XYZ"[row];
            }
        }
    }
    return s;
}

std::optional<Orientation> Orientation::parse(std::string_view text)
{
    if (text.size() != 6) return std::nullopt;
    Orientation o;
    o.m_.fill(0);
    for (int col = 0; col < 3; ++col) {
        const char sign = text[col * 2];
        const char ax = text[col * 2 + 1];
        if (sign != '+' && sign != '-') return std::nullopt;
        int row;
        switch (ax) {
        case 'X':
        case 'x': row = 0; break;
        case 'Y':
        case 'y': row = 1; break;
        case 'Z':
        case 'z': row = 2; break;
        default: return std::nullopt;
        }
        if (o.m_[row * 3 + 0] || o.m_[row * 3 + 1] || o.m_[row * 3 + 2]) return std::nullopt;
        o.m_[row * 3 + col] = static_cast<signed char>(sign == '+' ? 1 : -1);
    }
    if (!o.isProperRotation()) return std::nullopt;
    return o;
}

Vec3i Orientation::apply(const Vec3i& b) const
{
    return {m_[0] * b.x + m_[1] * b.y + m_[2] * b.z, m_[3] * b.x + m_[4] * b.y + m_[5] * b.z,
            m_[6] * b.x + m_[7] * b.y + m_[8] * b.z};
}

Vec3i Orientation::applyInverse(const Vec3i& w) const
{
    return {m_[0] * w.x + m_[3] * w.y + m_[6] * w.z, m_[1] * w.x + m_[4] * w.y + m_[7] * w.z,
            m_[2] * w.x + m_[5] * w.y + m_[8] * w.z};
}

Orientation Orientation::operator*(const Orientation& o) const
{
    Orientation r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            int s = 0;
            for (int k = 0; k < 3; ++k) s += m_[i * 3 + k] * o.m_[k * 3 + j];
            r.m_[i * 3 + j] = static_cast<signed char>(s);
        }
    return r;
}

Orientation Orientation::inverse() const
{
    Orientation r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m_[i * 3 + j] = m_[j * 3 + i];
    return r;
}

Axis Orientation::worldAxisOf(Axis body) const
{
    const int col = axisIndex(body);
    for (int row = 0; row < 3; ++row)
        if (m_[row * 3 + col] != 0) return axisFromIndex(row);
    return Axis::X;
}

int Orientation::worldSignOf(Axis body) const
{
    const int col = axisIndex(body);
    for (int row = 0; row < 3; ++row)
        if (m_[row * 3 + col] != 0) return m_[row * 3 + col];
    return 0;
}

bool Orientation::isProperRotation() const
{
    for (int i = 0; i < 3; ++i) {
        int rowCount = 0, colCount = 0;
        for (int j = 0; j < 3; ++j) {
            const int r = m_[i * 3 + j], c = m_[j * 3 + i];
            if (r < -1 || r > 1) return false;
            rowCount += r != 0;
            colCount += c != 0;
        }
        if (rowCount != 1 || colCount != 1) return false;
    }
    const int det = m_[0] * (m_[4] * m_[8] - m_[5] * m_[7]) - m_[1] * (m_[3] * m_[8] - m_[5] * m_[6]) +
                    m_[2] * (m_[3] * m_[7] - m_[4] * m_[6]);
    return det == 1;
}

} // namespace evmc::core
