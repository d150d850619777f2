// plug-in-fur-glass's registration: the common arguments only, and the new
// layer "Glass" returned.

#include <iterator>
#include <string>
#include <vector>

#include "procedure.hpp"
#include "procedure_params.hpp"

namespace fur::plugin {
namespace {

const GimpParamDef kGlassReturnValues[] = {
    param(GIMP_PDB_LAYER, "glass-layer", "The new layer \"Glass\""),
};

std::string glass_help_text() {
  return "Turns the object in the photo into clear or frosted glass (Khan et al.'s image-based "
         "material edit). The object is the selection (soft edges stay soft) or, with no "
         "selection, the layer's alpha. Glass recovers the object's shape as Fur does, fills the "
         "background behind the object from its surroundings, shows that background refracted "
         "by the shape (glass_refraction), blurred (glass_blur) and tinted (glass_tint_r, "
         "glass_tint_g, glass_tint_b), with the photo's highlights on top (glass_highlights). "
         "It adds the result as a new layer \"Glass\" above the layer: the image's size, in the "
         "image's precision, its alpha the object mask. Nothing else in the image changes, and "
         "the whole run is one undo step.\n\n"
         "Non-interactive runs take only their arguments. Interactive runs open the dialog (live "
         "preview, presets, the glass and shape settings) on the preset and settings of the last "
         "interactive run; \"Repeat\" runs with those without the dialog.\n\n"
         "Of the settings table's other keys, those of the shape recovery apply here; the fur's "
         "and the file keys are ignored.\n\n" +
         settings_help();
}

}  // namespace

void register_glass_procedure() {
  const std::vector<GimpParamDef> params = object_params(
      "The layer with the photo of the object; the glass layer goes above it");
  const std::string help = glass_help_text();
  gimp_install_procedure(kGlassProcedureName, "Turn the selected object into glass", help.c_str(),
                         "The Fur authors", "The Fur authors", FUR_VERSION, "_Glass...",
                         "RGB*, GRAY*", GIMP_PLUGIN, params.size(), std::size(kGlassReturnValues),
                         params.data(), kGlassReturnValues);
  gimp_plugin_menu_register(kGlassProcedureName, "<Image>/Filters/Render");
}

}  // namespace fur::plugin
