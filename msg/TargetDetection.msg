# The target found by Algorithm 1 in one camera image.
Header header        # the image's stamp and camera (optical) frame
bool found           # false: no area qualified (u, v, area are then 0)
float64 u            # px, centroid column (0 = centre of the left pixel column)
float64 v            # px, centroid row (0 = centre of the top pixel row)
uint32 area          # px, size of the selected area
uint32 num_areas     # number of qualifying dark areas (size >= min_area)
uint32 width         # px, the image's size (0: not known)
uint32 height
float64[3] spread    # px², the area's second central moments (uu, uv, vv); zeros: not known
                     # (with them target_localizer takes the centroid on the target's plane)
