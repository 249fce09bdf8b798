"""All parameters of the meshing stage, in one dataclass, validated once.

Distances are metres, angles degrees, times seconds. The paper's values are the defaults of the
``paper_*`` fields; the leakage filters and the fast path are this project's additions
(docs/meshing.md). ``config/mesher.yaml`` carries the same values with their units.
"""

import dataclasses
import math
from typing import Any, Dict, Mapping, Optional

from safe_teleop.dataclass_params import check_known_keys
from safe_teleop.errors import BadInput

PIPELINES = ("fast", "paper", "complete")


@dataclasses.dataclass
class MesherParams:
    """Parameters of ``mesh_object`` (both pipelines and the shared leakage filters)."""

    # --- input limits ---------------------------------------------------------------------
    max_points: int = 5_000_000          # more points than this is refused (BadInput)
    min_points: int = 10                 # fewer finite points: inflated-box fallback
    max_extent_m: float = 20.0           # a cloud wider than this is refused (BadInput, m)

    # --- leakage filters (both pipelines, world frame, z up) --------------------------------
    filters_enabled: bool = True
    filter_voxel_m: float = 0.005        # voxel edge of the density / support-plane grid (m)
    filter_min_points: int = 200         # fewer points: no density/component filter
    filter_coarsen_steps: int = 2        # double the filter voxel while the cloud is sparse:
    filter_min_points_per_voxel: float = 0.0  # fewer points per occupied voxel (or a median
    #                                      below density_min_neighbors occupied neighbours)
    density_rel: float = 0.35            # keep voxels with >= density_rel * median occupied
    density_min_neighbors: int = 3       # ... and >= this many occupied voxels among their 26
    min_kept_frac: float = 0.2           # the filters keep less than this fraction: noise
    regrow_steps: int = 3                # grow kept voxels back into occupied neighbours (rims)
    cluster_voxel_m: float = 0.01        # voxel edge of the connectivity grid (26-neighbours, m)
    cluster_join_min_frac: float = 0.02  # other components with >= this fraction of the
    cluster_join_m: float = 0.05         # largest's points are kept within this of it (m)
    cluster_join_depth_m: float = 0.25   # ... or at most this farther from the camera (m)
    cluster_keep_frac: float = 0.3       # (no camera position) keep those >= this fraction
    support_enabled: bool = True         # remove a band of the supporting (horizontal) surface
    support_band_m: float = 0.008        # half-thickness of the removed band (m)
    support_max_tilt_deg: float = 3.0    # a support plane's normal is within this of world +z
    support_min_frac: float = 0.03       # the band holds at least this fraction of voxels ...
    support_max_frac: float = 0.6        # ... and at most this fraction (else it is the object)
    support_max_below_ratio: float = 0.1  # voxels below the band <= this x voxels in it
    support_ransac_iters: int = 160      # plane hypotheses tried
    support_extend: bool = True          # extend the hull down to the support plane it rests on
    support_extend_below_m: float = 0.005  # ... and this far below it (plane-fit slack, m)
    ransac_seed: int = 7                 # fixed seed: the same cloud gives the same mesh

    # --- hull (both pipelines) ---------------------------------------------------------------
    scale: float = 1.05                  # uniform scale about the centroid (paper: 1.05)
    margin_m: float = 0.0                # extra outward offset of every hull face (m)
    rim_margin_px: float = 1.0           # ... plus this many pixel footprints at the object's
    pixel_angle_rad: float = 0.0019      # range (one pixel of the Xtion: 1 / 525 rad); the
    #                                      rim pixels are the ones flying pixels replace
    max_triangles: int = 5000            # the hull is bounded to this many triangles
    min_thickness_m: float = 0.01        # thinner than this along any axis: oriented box

    # --- fallback: inflated oriented box -----------------------------------------------------
    fallback_margin_m: float = 0.01      # added on every side of the points' oriented box (m)
    fallback_min_extent_m: float = 0.04  # minimum edge length of the fallback box (m)

    # --- fast path ---------------------------------------------------------------------------
    # (uses the filter grid; the hull is exact over the original points of the kept voxels)

    # --- occlusion-aware completion (pipeline "complete", multi-view fusion) -----------------
    complete_depth_factor: float = 1.5   # the object reaches at most this x its largest extent
    #                                      across the view behind its nearest visible point
    complete_min_depth_m: float = 0.02   # ... at least this deep (m)
    complete_max_depth_m: float = 0.6    # ... at most this deep (m)
    complete_ray_samples: int = 1500     # rays completed besides the hull candidates' (count)
    complete_cell_px: float = 3.0        # silhouette grid cell, in median point spacings
    complete_grid_points: int = 20000    # at most this many points build the grid (count)
    complete_sym_min_ratio: float = 0.1  # a row's lateral extremes this x its chord behind its
    #                                      front: its cross-section is taken as symmetric
    complete_sym_margin: float = 0.1     # ... and as deep as 2 (1 + this) x that offset
    complete_sym_pad_m: float = 0.01     # ... plus this (m; also after complete_top_factor)
    complete_top_min_ratio: float = 0.15  # a column whose points reach this x its chord
    #                                       behind its front shows the depth (a top face)
    complete_top_factor: float = 1.2     # ... the object reaches this x that behind it
    complete_min_cells: int = 32         # ... both only on chords of this many grid cells or more
    # occluder-aware completion (``occlusion``; only with a scene cloud of the view)
    occlusion_margin_m: float = 0.02     # a scene cell this much nearer than the object occludes
    occlusion_ring_cells: int = 2        # ... compared with the silhouette within these cells
    occlusion_support_m: float = 0.015   # scene points this close to the support plane: table
    occlusion_extend_m: float = 0.15     # size prior: hidden part at most this beyond the
    #                                      silhouette (m, at the object's median range)
    occlusion_depth_m: float = 0.25      # far bound behind the median visible range (m)
    occlusion_near_m: float = 0.1        # hidden part no nearer than the median visible - this
    occlusion_min_seed_cells: int = 8    # an occluder borders the silhouette along this many
    occlusion_band_m: float = 0.06       # ... within the silhouette's rows / columns + this (m;
    #                                      < 0: anywhere within the size prior)
    occlusion_scene_points: int = 100000  # the scene cloud is thinned to this many (count)
    occlusion_max_cells: int = 250000    # grid cells at most (coarser cells beyond; count)
    occlusion_max_rays: int = 4000       # outline cells whose rays are added at most (count)
    fuse_max_views: int = 8              # views of one object kept for fusion (count)
    fuse_min_overlap: float = 0.9        # a new view joins when this share of its visible
    #                                      hull's vertices lies inside the held hull grown by
    fuse_overlap_margin_m: float = 0.03  # ... this much (m); else the object moved: restart

    # --- the paper's pipeline ----------------------------------------------------------------
    paper_voxel1_m: float = 0.02          # first voxel downsample (m)
    paper_dbscan_eps_m: float = 0.10      # DBSCAN epsilon (m)
    paper_dbscan_min_points: int = 50     # DBSCAN minPts
    paper_voxel2_m: float = 0.01          # second voxel downsample, Poisson input (m)
    paper_dense_points: int = 110_000     # N above this: dense settings
    paper_normal_radius_dense_m: float = 0.10   # normal-estimation radius, dense (m)
    paper_normal_radius_sparse_m: float = 0.20  # normal-estimation radius, sparse (m)
    paper_normal_max_nn: int = 30         # KD-tree hybrid search: max neighbours
    paper_poisson_depth_dense: int = 12   # Poisson octree depth, dense
    paper_poisson_depth_sparse: int = 9   # Poisson octree depth, sparse (not given by the paper)
    paper_prune_quantile_dense: float = 0.10   # drop vertices below this density quantile
    paper_prune_quantile_sparse: float = 0.85  # ... sparse clouds
    paper_max_triangles: int = 5000       # quadric decimation target
    paper_hull_with_points: bool = False  # hull also over the Poisson input points (not the
    #                                       paper: makes it as conservative as the fast path)

    def validate(self) -> "MesherParams":
        """Check every value once; raise BadInput naming the first bad one. Returns self."""
        positive = ("max_extent_m", "filter_voxel_m", "cluster_voxel_m", "support_band_m", "scale",
                    "fallback_min_extent_m", "paper_voxel1_m", "paper_dbscan_eps_m",
                    "paper_voxel2_m", "paper_normal_radius_dense_m",
                    "paper_normal_radius_sparse_m", "min_thickness_m", "complete_depth_factor",
                    "complete_min_depth_m", "complete_max_depth_m", "complete_cell_px",
                    "complete_top_factor", "occlusion_extend_m", "occlusion_depth_m")
        non_negative = ("filter_min_points_per_voxel", "rim_margin_px", "pixel_angle_rad",
                        "cluster_join_depth_m",
                        "cluster_join_m", "support_extend_below_m", "margin_m",
                        "fallback_margin_m", "density_rel", "fuse_overlap_margin_m",
                        "complete_sym_min_ratio", "complete_sym_margin", "complete_sym_pad_m",
                        "complete_top_min_ratio", "occlusion_margin_m", "occlusion_support_m",
                        "occlusion_near_m")
        fractions = ("min_kept_frac", "cluster_keep_frac", "cluster_join_min_frac",
                     "support_min_frac", "support_max_frac",
                     "support_max_below_ratio", "paper_prune_quantile_dense",
                     "paper_prune_quantile_sparse", "fuse_min_overlap")
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and not math.isfinite(value):
                raise BadInput("mesher parameter %s must be finite, got %r" % (f.name, value))
        for name in positive:
            if not getattr(self, name) > 0:
                raise BadInput("mesher parameter %s must be > 0, got %r"
                               % (name, getattr(self, name)))
        for name in non_negative:
            if getattr(self, name) < 0:
                raise BadInput("mesher parameter %s must be >= 0, got %r"
                               % (name, getattr(self, name)))
        for name in fractions:
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise BadInput("mesher parameter %s must be in [0, 1], got %r"
                               % (name, getattr(self, name)))
        if self.scale < 1.0:
            raise BadInput("mesher parameter scale must be >= 1 (a smaller hull is not "
                           "conservative), got %r" % self.scale)
        if self.max_triangles < 20 or self.paper_max_triangles < 20:
            raise BadInput("max_triangles must be >= 20")
        if self.min_points < 1 or self.max_points < self.min_points:
            raise BadInput("need 1 <= min_points <= max_points")
        if not 0 <= self.support_max_tilt_deg < 90:
            raise BadInput("support_max_tilt_deg must be in [0, 90)")
        if self.paper_dbscan_min_points < 1 or self.paper_normal_max_nn < 3:
            raise BadInput("paper_dbscan_min_points must be >= 1, paper_normal_max_nn >= 3")
        if not (1 <= self.paper_poisson_depth_sparse <= 16
                and 1 <= self.paper_poisson_depth_dense <= 16):
            raise BadInput("Poisson depths must be in [1, 16]")
        if not 0 <= self.filter_coarsen_steps <= 6:
            raise BadInput("filter_coarsen_steps must be in [0, 6]")
        if self.complete_min_depth_m > self.complete_max_depth_m:
            raise BadInput("complete_min_depth_m must be <= complete_max_depth_m")
        if (self.complete_ray_samples < 1 or self.fuse_max_views < 1 or self.complete_min_cells < 1
                or self.complete_grid_points < 100):
            raise BadInput("complete_ray_samples and fuse_max_views must be >= 1, "
                           "complete_grid_points >= 100")
        if (self.occlusion_ring_cells < 0 or self.occlusion_scene_points < 100
                or self.occlusion_min_seed_cells < 1
                or self.occlusion_max_cells < 100 or self.occlusion_max_rays < 4):
            raise BadInput("occlusion_ring_cells must be >= 0, occlusion_min_seed_cells >= 1, "
                           "occlusion_scene_points and occlusion_max_cells >= 100, "
                           "occlusion_max_rays >= 4")
        if self.support_ransac_iters < 1:
            raise BadInput("support_ransac_iters must be >= 1")
        return self

    @classmethod
    def from_dict(cls, values: Optional[Mapping[str, Any]]) -> "MesherParams":
        """Build from a mapping (YAML, rosparam); unknown keys are an error. Validated."""
        values = dict(values or {})
        check_known_keys(cls, values, "mesher")
        kwargs = {}  # type: Dict[str, Any]
        for name, value in values.items():
            default = getattr(cls, name)
            try:
                if isinstance(default, bool):
                    if not isinstance(value, bool):
                        raise TypeError("expected true/false")
                    kwargs[name] = value
                elif isinstance(default, int):
                    if isinstance(value, bool) or float(value) != int(value):
                        raise TypeError("expected an integer")
                    kwargs[name] = int(value)
                else:
                    kwargs[name] = float(value)
            except (TypeError, ValueError) as exc:
                raise BadInput("mesher parameter %s=%r: %s" % (name, value, exc)) from None
        return cls(**kwargs).validate()

    def to_dict(self) -> Dict[str, Any]:
        return dataclasses.asdict(self)


def load_yaml(path: str) -> MesherParams:
    """MesherParams from a YAML file: its ``mesher:`` section (config/mesher.yaml) or, when
    there is none, the whole file as a flat mapping."""
    import yaml

    try:
        with open(path) as f:
            data = yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise BadInput("cannot read mesher parameters from %s: %s" % (path, exc)) from None
    if not isinstance(data, dict):
        raise BadInput("%s: expected a mapping of mesher parameters" % path)
    section = data.get("mesher", data)
    if not isinstance(section, dict):
        raise BadInput("%s: `mesher` must be a mapping" % path)
    return MesherParams.from_dict(section)
