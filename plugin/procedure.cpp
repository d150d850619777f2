#include "procedure.hpp"

#include <iterator>
#include <string>
#include <vector>

#include "procedure_params.hpp"

namespace fur::plugin {
namespace {

std::vector<GimpParamDef> fur_params() {
  std::vector<GimpParamDef> params =
      object_params("The layer with the photo of the object; the fur layer goes above it");
  params.insert(params.end(), {
      param(GIMP_PDB_CHANNEL, "density-channel",
            "A channel painted with the fur's density: white = full hair_density, black = no fur; "
            "-1 for none"),
      param(GIMP_PDB_CHANNEL, "length-channel",
            "A channel that scales hair_length (white = the full length); -1 for none"),
      param(GIMP_PDB_LAYER, "direction-layer",
            "A layer that combs the fur: red above 50% combs right, below left; green above 50% up, "
            "below down; mid-grey leaves the fur as g_x, g_y, g_z style it; -1 for none"),
      param(GIMP_PDB_LAYER, "color-layer",
            "A layer that sets the fur's colour at each root; -1 for none"),
      param(GIMP_PDB_INT32, "add-depth-channel",
            "TRUE (1): also add the fur's depth as a channel \"Fur depth\" (white = the highest fur, "
            "black = none) to mask with; FALSE (0): only the layer"),
  });
  return params;
}

const GimpParamDef kReturnValues[] = {
    param(GIMP_PDB_LAYER, "fur-layer", "The new layer \"Fur\""),
};

std::string help_text() {
  return "Adds rendered fur to the object in the photo. The object is the selection (soft edges "
         "stay soft) or, with no selection, the layer's alpha. Fur recovers the object's shape "
         "from the photo's shading, grows strands on it, lights them with the photo's own light "
         "and adds them as a new layer \"Fur\" above the layer: the image's size, with alpha, in "
         "the image's precision. Nothing else in the image changes, and the whole run is one "
         "undo step.\n\n"
         "Non-interactive runs take only their arguments. Interactive runs open the dialog (live "
         "preview, presets, every setting, the maps) on the preset and settings of the last "
         "interactive run; \"Repeat\" runs with those without the dialog. The maps are chosen "
         "anew: they belong to their image.\n\n"
         "Maps and colour come from the density-channel, length-channel, direction-layer and "
         "color-layer arguments; the settings table's file keys (file, mask, fur_mask, "
         "length_map, color_map, background_image, output_prefix) are for the fur command and "
         "are ignored here.\n\n" +
         settings_help();
}

}  // namespace

void register_fur_procedure() {
  const std::vector<GimpParamDef> params = fur_params();
  const std::string help = help_text();
  gimp_install_procedure(kProcedureName, "Add rendered fur to the selected object", help.c_str(),
                         "The Fur authors", "The Fur authors", FUR_VERSION, "_Fur...",
                         "RGB*, GRAY*", GIMP_PLUGIN, params.size(), std::size(kReturnValues),
                         params.data(), kReturnValues);
  gimp_plugin_menu_register(kProcedureName, "<Image>/Filters/Render");
}

}  // namespace fur::plugin
