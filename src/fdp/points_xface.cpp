// Xface's XML FDP: export only.
#include "fdp/point_export_text.h"
#include "fdp/point_format_parts.h"

namespace fdp {

std::string exportXface(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces,
                        std::string_view modelName)
{
    std::string out =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<xfdp>\n  <head>\n    <file version=\"0.2\"/>\n"
        "  </head>\n  <source>\n    <entity alias=\"Rest\" category=\"Expression\">\n      <mesh file=\"" +
        xmlAttribute(modelName) + "\" format=\"wrl\"/>\n    </entity>\n  </source>\n";
    for (const FeaturePoint& p : inCatalogueOrder(file)) {
        if (p.positionOnly())
            continue;  // Xface names a control vertex, never a bare position
        out += "  <fdp name=\"" + formatFeaturePointId(p.id()) + "\" index=\"" + std::to_string(p.vertex) +
               "\" affects=\"" + xmlAttribute(surfaceNameOf(surfaces, p.surface)) + "\">\n    <indices>" +
               std::to_string(p.vertex) + "</indices>\n  </fdp>\n";
    }
    return out + "</xfdp>\n";
}

}  // namespace fdp
