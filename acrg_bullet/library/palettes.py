"""The colours of the asset library (RGBA, components in 0..1): every builder takes its colours here.

Two palettes share this module. The room palette colours furniture (:mod:`.furniture`) and the
room's fixtures (:mod:`.structure`: rugs, paintings, windows, doors, mirrors); the object palette
colours the 22 target categories (:mod:`.targets`). They agree on ``WHITE`` and ``GREY``; for nine
other names the objects were given slightly different shades, which are kept here under an
``OBJECT_`` prefix (``targets`` imports them under the plain name): merging them would change the
bytes of the committed assets, so it belongs to a new material set with a new ``LIBRARY_VERSION``.
"""

from __future__ import annotations

from acrg_bullet.library.parts import RGBA

# --- both palettes ------------------------------------------------------------------------------

WHITE: RGBA = (0.92, 0.92, 0.90, 1.0)
GREY: RGBA = (0.55, 0.56, 0.57, 1.0)

# --- the room palette: furniture and structure ---------------------------------------------------

CREAM: RGBA = (0.89, 0.84, 0.72, 1.0)
BLACK: RGBA = (0.11, 0.11, 0.12, 1.0)
CHARCOAL: RGBA = (0.24, 0.24, 0.26, 1.0)
STEEL: RGBA = (0.70, 0.72, 0.74, 1.0)
DARK_STEEL: RGBA = (0.40, 0.42, 0.44, 1.0)
OAK: RGBA = (0.72, 0.54, 0.34, 1.0)
WALNUT: RGBA = (0.40, 0.26, 0.16, 1.0)
PINE: RGBA = (0.83, 0.69, 0.49, 1.0)
GOLD: RGBA = (0.72, 0.60, 0.32, 1.0)
OCHRE: RGBA = (0.80, 0.62, 0.28, 1.0)
RED: RGBA = (0.60, 0.26, 0.23, 1.0)
BLUE: RGBA = (0.29, 0.38, 0.53, 1.0)
GREEN: RGBA = (0.38, 0.48, 0.38, 1.0)
SAND: RGBA = (0.76, 0.70, 0.60, 1.0)
STONE: RGBA = (0.80, 0.79, 0.76, 1.0)
GRANITE: RGBA = (0.20, 0.20, 0.22, 1.0)
GLASS_DARK: RGBA = (0.06, 0.06, 0.07, 1.0)
GLASS_LIGHT: RGBA = (0.74, 0.85, 0.88, 1.0)
WINDOW_GLASS: RGBA = (0.66, 0.78, 0.86, 1.0)
MIRROR: RGBA = (0.80, 0.86, 0.90, 1.0)
LEAF: tuple[RGBA, ...] = ((0.24, 0.45, 0.22, 1.0), (0.32, 0.54, 0.27, 1.0), (0.19, 0.37, 0.19, 1.0))
SOIL: RGBA = (0.25, 0.18, 0.12, 1.0)
TERRACOTTA: RGBA = (0.70, 0.40, 0.28, 1.0)
CARDBOARD: RGBA = (0.71, 0.56, 0.38, 1.0)

# --- the object palette: the target categories ---------------------------------------------------

OFF_WHITE: RGBA = (0.90, 0.88, 0.82, 1.0)
OBJECT_CREAM: RGBA = (0.90, 0.84, 0.68, 1.0)
OBJECT_BLACK: RGBA = (0.08, 0.08, 0.09, 1.0)
OBJECT_CHARCOAL: RGBA = (0.22, 0.22, 0.24, 1.0)
OBJECT_STEEL: RGBA = (0.72, 0.73, 0.75, 1.0)
OBJECT_DARK_STEEL: RGBA = (0.45, 0.47, 0.50, 1.0)
WOOD_LIGHT: RGBA = (0.76, 0.60, 0.42, 1.0)
WOOD_MID: RGBA = (0.55, 0.38, 0.22, 1.0)
WOOD_DARK: RGBA = (0.33, 0.21, 0.12, 1.0)
OBJECT_RED: RGBA = (0.64, 0.20, 0.18, 1.0)
OBJECT_BLUE: RGBA = (0.26, 0.36, 0.55, 1.0)
OBJECT_GREEN: RGBA = (0.36, 0.50, 0.36, 1.0)
MUSTARD: RGBA = (0.80, 0.64, 0.28, 1.0)
COPPER: RGBA = (0.70, 0.45, 0.30, 1.0)
SCREEN: RGBA = (0.05, 0.07, 0.11, 1.0)
OBJECT_GLASS: RGBA = (0.62, 0.72, 0.76, 1.0)
LIT_GREEN: RGBA = (0.35, 0.95, 0.55, 1.0)
LIT_RED: RGBA = (1.00, 0.30, 0.25, 1.0)
WARM_LIGHT: RGBA = (1.00, 0.93, 0.70, 1.0)

# --- the clutter and furnishing palette (library v2): textiles, glass, fruit, wicker -------------
# Shared by the small non-target objects (:mod:`.clutter`) and the new furniture (:mod:`.furnishings`),
# alongside the two palettes above; each shade recurs in several kinds so colour does not give one away.

TEAL: RGBA = (0.22, 0.47, 0.49, 1.0)
ROSE: RGBA = (0.78, 0.53, 0.53, 1.0)
LINEN: RGBA = (0.85, 0.81, 0.72, 1.0)
NAVY: RGBA = (0.15, 0.19, 0.31, 1.0)
OLIVE: RGBA = (0.44, 0.44, 0.24, 1.0)
LAVENDER: RGBA = (0.60, 0.56, 0.72, 1.0)
ORANGE: RGBA = (0.88, 0.50, 0.15, 1.0)
APPLE_RED: RGBA = (0.68, 0.13, 0.12, 1.0)
PEAR_GREEN: RGBA = (0.64, 0.70, 0.30, 1.0)
LEMON: RGBA = (0.93, 0.81, 0.28, 1.0)
AMBER: RGBA = (0.52, 0.30, 0.10, 1.0)
BOTTLE_GREEN: RGBA = (0.11, 0.25, 0.15, 1.0)
WICKER: RGBA = (0.72, 0.58, 0.38, 1.0)
CORK: RGBA = (0.66, 0.50, 0.34, 1.0)
WAX: RGBA = (0.95, 0.93, 0.85, 1.0)
PAPER: RGBA = (0.96, 0.96, 0.93, 1.0)
