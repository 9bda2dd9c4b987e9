#include "chain/quantity_spec.hpp"

#include "io/json_input.hpp"
#include "io/text.hpp"

namespace stripview {

bool quantitySigned(const QuantitySpec& q) {
    if (q.difference) return true;
    if (q.envelope == Envelope::Range) return false;
    return quantityInfo(q.quantity).signedValue;
}

namespace {

std::string knownNames(const ChainInfo& info) {
    std::string fields, quantities;
    for (const FieldInfo& f : info.fields) fields += (fields.empty() ? "" : ", ") + printable(f.name, 40);
    size_t n = 0;
    const QuantityInfo* all = kinematicQuantities(n);
    for (size_t i = 0; i < n; ++i) quantities += (i ? ", " : "") + std::string(all[i].name);
    return "fields: " + fields + "; quantities: " + quantities + "; envelopes: max:Q, min:Q, range:Q; two runs: diff:Q";
}

// "max:", "min:", "range:" in front; removed from `text`.
Envelope takeEnvelope(std::string& text) {
    for (const auto& [prefix, e] : {std::pair<const char*, Envelope>{"max:", Envelope::Max},
                                    {"min:", Envelope::Min}, {"range:", Envelope::Range}}) {
        const std::string p = prefix;
        if (text.rfind(p, 0) == 0) {
            text = text.substr(p.size());
            return e;
        }
    }
    return Envelope::None;
}

const char* envelopeName(Envelope e) {
    switch (e) {
        case Envelope::Max: return "max";
        case Envelope::Min: return "min";
        case Envelope::Range: return "range";
        case Envelope::None: break;
    }
    return "";
}

}  // namespace

QuantitySpec parseQuantitySpec(const ChainInfo& info, const std::string& text) {
    QuantitySpec q;
    std::string rest = text;
    if (rest.rfind("diff:", 0) == 0) {
        q.difference = true;
        rest = rest.substr(5);
    }
    q.envelope = takeEnvelope(rest);
    if (rest.empty() && q.envelope == Envelope::None && !q.difference) return q;  // the first field
    const bool field = rest.rfind("field:", 0) == 0;
    const std::string name = field ? rest.substr(6) : rest;
    if (!field && quantityFromName(name, q.quantity)) return q;
    q.quantity = Quantity::Field;
    q.field = info.fieldIndex(name);
    if (q.field < info.fieldCount()) return q;
    throw InputError("no field or quantity '" + printable(text, 40) + "' (" + knownNames(info) + ")");
}

std::string quantitySpecName(const ChainInfo& info, const QuantitySpec& q) {
    const std::string base = q.quantity == Quantity::Field ? "field:" + info.fields.at(q.field).name
                                                           : std::string(quantityInfo(q.quantity).name);
    const std::string e = q.envelope == Envelope::None ? base : std::string(envelopeName(q.envelope)) + ":" + base;
    return q.difference ? "diff:" + e : e;
}

std::string quantityUnit(const ChainInfo& info, const QuantitySpec& q) {
    return q.quantity == Quantity::Field ? info.fields.at(q.field).unit : quantityInfo(q.quantity).unit;
}

std::string quantityTitle(const ChainInfo& info, const QuantitySpec& q) {
    std::string t = q.quantity == Quantity::Field ? info.fields.at(q.field).name : quantityInfo(q.quantity).name;
    if (q.envelope != Envelope::None) t = std::string(envelopeName(q.envelope)) + " " + t;
    if (q.difference) t += ", A - B";
    const std::string unit = quantityUnit(info, q);
    return unit.empty() ? t : t + " [" + unit + "]";
}

std::string bodyFieldTitle(const ChainInfo& info) {
    const std::string name = info.bodyField.name.empty() ? "body field" : printable(info.bodyField.name);
    return info.bodyField.unit.empty() ? name : name + " [" + printable(info.bodyField.unit) + "]";
}

std::vector<std::pair<std::string, std::string>> quantityChoices(const ChainInfo& info, bool envelopes) {
    std::vector<std::pair<std::string, std::string>> out;
    QuantitySpec q;
    for (q.field = 0; q.field < info.fieldCount(); ++q.field)
        out.emplace_back(quantitySpecName(info, q), quantityTitle(info, q));
    q.field = 0;
    size_t n = 0;
    const QuantityInfo* all = kinematicQuantities(n);
    for (size_t i = 0; i < n; ++i) {
        q.quantity = all[i].quantity;
        out.emplace_back(quantitySpecName(info, q), quantityTitle(info, q));
    }
    if (!envelopes) return out;
    const size_t instantaneous = out.size();
    for (Envelope e : {Envelope::Max, Envelope::Min, Envelope::Range})
        for (size_t i = 0; i < instantaneous; ++i) {
            QuantitySpec spec = parseQuantitySpec(info, out[i].first);
            spec.envelope = e;
            out.emplace_back(quantitySpecName(info, spec), quantityTitle(info, spec) + " over the run");
        }
    return out;
}

HermiteValues plateHermite(const ChainInfo& info, size_t plate, const StripState& s, const QuantitySpec& q) {
    return quantityHermite(s, info.types.at(info.plateType.at(plate)).pitch, q.quantity);
}

void showQuantity(const ChainInfo& info, const QuantitySpec& q, std::vector<StripState>& states) {
    if (q.quantity == Quantity::Field) return;
    for (size_t i = 0; i < states.size() && i < info.plateCount(); ++i)
        setField(states[i], plateHermite(info, i, states[i], q));
}

}  // namespace stripview
