"""Rolling-friction coefficients by runway surface: the document's Table 2.

Table 2 gathers three sources ([KOHLMAN 92], [CURREY 88], [TORENBEEK 88]). Each
preset below is the value the document uses or the one its sources agree on; where
Table 2 gives a range, the preset is the lower end and the range is kept beside it
so a what-if can bracket it.
"""
from types import MappingProxyType

#: surface name -> (mu preset [-], (low, high) range of Table 2, note)
SURFACES = MappingProxyType({
    "concrete": (0.02, (0.008, 0.05),
                 "concrete or asphalt, dry or wet; 0.02 per TORENBEEK 88 and the document's example"),
    "asphalt": (0.02, (0.008, 0.05), "as concrete (Table 2 groups them)"),
    "firm_snow": (0.02, (0.02, 0.02), "firm snow, KOHLMAN 92"),
    "ice": (0.02, (0.02, 0.02), "ice, KOHLMAN 92"),
    "gravel": (0.04, (0.04, 0.04), "gravel, TORENBEEK 88"),
    "grass": (0.05, (0.05, 0.05), "dry short grass, firm ground; all three sources; the document's Bild 7"),
    "long_grass": (0.10, (0.10, 0.10), "dry long grass, firm ground, KOHLMAN 92 and TORENBEEK 88"),
    "soft_ground": (0.10, (0.10, 0.30), "soft ground, 0.10 to 0.30 (KOHLMAN 92, TORENBEEK 88)"),
})


def surface_mu(surface: str) -> float:
    """Rolling-friction coefficient mu [-] of a named surface of Table 2."""
    try:
        return SURFACES[surface][0]
    except (KeyError, TypeError):
        raise ValueError(
            f"surface: unknown surface {surface!r}; known: {', '.join(SURFACES)}"
        ) from None
