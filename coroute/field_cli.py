"""The field commands of ``coroute`` (registered by :mod:`coroute.cli`): export, detect, map, fly,
and the map-based ``generate`` inputs.

::

    coroute export STATE UAV UGV --format qgc|nav2|geojson|kml --out FILE [--origin LAT,LON]
                   [--altitude M] [--per-sortie] [--nav2-frame gps|map]
    coroute generate coverage (--polygon F.geojson | --polygon-xy "x,y x,y ...") --camera hfov=..,vfov=..,altitude=..
                   --roads F.yaml|F.osm [--pattern lawnmower|grid] [--angle DEG] [--min-fraction F]
                   [--origin LAT,LON] [--vehicles NAME] [--rnp-spacing M] [--no-junctions] [--cells F.geojson] --out DIR
    coroute generate osm --file F.osm [--aois N] [--seed S] [--rnp-spacing M] [--no-junctions] [--vehicles NAME]
                   [--origin LAT,LON] --out DIR
    coroute detect STATE UAV UGV --camera ... --out REPORT.geojson [--origin LAT,LON] [--images DIR] [--execution F]
                   [--detector vision-chat|scene] [--scene F.geojson] [--base-url URL] [--model M] [--prompt-file F]
    coroute map FILE.geojson... --out FILE.png
    coroute fly STATE UAV UGV --vehicle uav|ugv [--origin LAT,LON] [--connect URL] [--nav2-mode gps|map]

See ``docs/field.md``.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from . import argtypes

#: ``coroute generate`` families built from map files rather than seeds alone.
MAP_FAMILIES = ("coverage", "osm")
#: Image suffixes ``coroute detect --images DIR`` looks for, per AOI id.
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".webp")


def _field_errors():
    from .coverage import CoverageError
    from .detect import DetectorError, UnknownDetectorError
    from .io.export import ExportError
    from .io.osm import OsmError

    return CoverageError, DetectorError, UnknownDetectorError, ExportError, OsmError, ImportError


def _origin(args):
    from .io.export import parse_origin

    return None if args.origin is None else parse_origin(args.origin)


# --------------------------------------------------------------------- generate
def add_generate_arguments(p) -> None:
    """The ``coroute generate coverage|osm`` options, on the generate parser."""
    g = p.add_argument_group("coverage and osm (map files)")
    g.add_argument("--polygon", metavar="F.geojson", help="coverage: the survey polygon (GeoJSON, lon/lat)")
    g.add_argument("--polygon-xy", metavar='"x,y x,y ..."', help="coverage: the polygon in the roads' local metres")
    g.add_argument("--camera", metavar="hfov=DEG,vfov=DEG,altitude=M[,overlap=F]", help="coverage: the camera")
    g.add_argument("--roads", metavar="F.yaml|F.osm",
                   help="coverage: the road network (a state file's roads, RNPs, depot and vehicles, or an OSM map)")
    g.add_argument("--pattern", default="lawnmower", help="coverage: lawnmower (default) or grid")
    g.add_argument("--angle", type=float, metavar="DEG", help="coverage: the rows' direction (from east, CCW)")
    g.add_argument("--min-fraction", type=float, default=0.0, metavar="F",
                   help="coverage: drop cells overlapping the polygon by at most F of a cell (default 0)")
    g.add_argument("--file", metavar="F.osm", help="osm: the OpenStreetMap XML file")
    g.add_argument("--aois", type=int, default=10, metavar="N", help="osm: random AOIs to draw (default 10)")
    g.add_argument("--rnp-spacing", type=float, metavar="M", help="osm maps: an RNP every M metres of road")
    g.add_argument("--no-junctions", action="store_true", help="osm maps: junctions and road ends are not RNPs")
    g.add_argument("--vehicles", metavar="NAME", help="vehicle preset: paper, field or rarp "
                                                      "(default: the state file's, or paper on an OSM map)")
    g.add_argument("--origin", metavar="LAT,LON", help="a planar roads file's (0, 0) in WGS84 (for a GeoJSON "
                                                       "polygon), or an OSM map's local origin")
    g.add_argument("--name", help="the mission's name")
    g.add_argument("--cells", metavar="F.geojson", help="coverage: also write the polygon and cells as GeoJSON")


def cmd_generate_map(args, *, user_error) -> int:
    """``coroute generate coverage|osm``: one state file from map inputs."""
    try:
        if args.size is not None or args.count != 1:
            raise user_error(f"generate {args.family}: takes no --size or --count (one mission per map)")
        instance = _coverage(args, user_error) if args.family == "coverage" else _osm(args, user_error)
    except _field_errors() as exc:
        raise user_error(str(exc)) from None
    from .io import write_state

    path = write_state(instance, Path(args.out) / f"{instance.name}.yaml")
    aois = len(instance.aoi_indices)
    print(f"wrote {path}: {aois} AOIs, {len(instance.rnp_indices)} RNPs, depot {instance.depot}")
    return 0


def _network(path: Path, args):
    from .io.osm import read_osm
    from .osm import road_network

    return road_network(read_osm(path), spacing_m=args.rnp_spacing, junctions=not args.no_junctions,
                        origin=_origin(args))


def _vehicles(name, user_error):
    """The ``(uav, ugv, recharge)`` of a preset name, or None for "keep the roads file's"."""
    from .osm import VEHICLES

    if name is None:
        return None
    if name not in VEHICLES:
        raise user_error(f"--vehicles: unknown preset {name!r}; expected one of {', '.join(VEHICLES)}")
    return VEHICLES[name]


def _osm(args, user_error):
    from .osm import osm_instance, random_aois

    if not args.file:
        raise user_error("generate osm: --file F.osm is required")
    network = _network(Path(args.file), args)
    vehicles = args.vehicles or "paper"
    uav = _vehicles(vehicles, user_error)[0]
    try:
        aois = random_aois(network, args.aois, uav, seed=args.seed)
        name = args.name or f"osm-{Path(args.file).stem}-{args.seed:04d}"
        instance = osm_instance(network, aois, vehicles=vehicles, name=name, seed=args.seed)
    except ValueError as exc:
        raise user_error(str(exc)) from None
    if network.dropped_nodes:
        print(f"note: {network.dropped_nodes} road node(s) outside the largest connected road network were dropped")
    return instance


def _coverage(args, user_error):
    from .coverage import Camera, coverage_cells, coverage_instance, parse_xy, polygon_from_xy, read_polygon
    from .io import read_state
    from .io.export import export_frame
    from .osm import osm_instance

    if not args.camera or not args.roads or (args.polygon is None) == (args.polygon_xy is None):
        raise user_error("generate coverage: needs --camera, --roads and one of --polygon / --polygon-xy")
    roads = Path(args.roads)
    vehicles = _vehicles(args.vehicles, user_error)
    if roads.suffix.lower() in (".osm", ".xml"):
        base = osm_instance(_network(roads, args), (), name=roads.stem)
        vehicles = vehicles or _vehicles("paper", user_error)
    else:
        base = read_state(roads)
        if args.origin is not None and base.frame.kind == "geodetic":
            raise user_error(f"--origin: {roads} is geodetic already; its frame places it")
    geo = base.frame if base.frame.kind == "geodetic" else (
        export_frame(base, _origin(args)) if args.origin is not None else None)
    if args.polygon is not None:
        if geo is None:
            raise user_error(f"--polygon: a GeoJSON polygon is in lon/lat but {roads} is planar: give --origin "
                             "LAT,LON of its (0, 0), or the polygon in metres with --polygon-xy")
        polygon = read_polygon(args.polygon, geo)
    else:
        polygon = polygon_from_xy(parse_xy(args.polygon_xy))
    camera = Camera.parse(args.camera)
    coverage = coverage_cells(polygon, camera, pattern=args.pattern, angle_deg=args.angle,
                              min_fraction=args.min_fraction)
    instance = coverage_instance(coverage, base, name=args.name, vehicles=vehicles)
    if args.cells:
        if geo is None:
            raise user_error("--cells: GeoJSON needs WGS84 positions: give --origin LAT,LON")
        from .coverage import cells_geojson
        from .io.atomic import atomic_write_text
        from .io.export.geo import dump_json

        atomic_write_text(args.cells, dump_json(cells_geojson(coverage, geo)))
    across, along = camera.footprint_m
    print(f"coverage: polygon {coverage.area_m2:.1f} m^2, footprint {across:.2f} x {along:.2f} m, "
          f"{len(coverage.centres)} cells ({args.pattern}, rows at {coverage.angle_deg:.1f} deg)")
    return instance


# --------------------------------------------------------------------- commands
def register(sub, *, user_error) -> None:
    """Add the export, detect and map sub-commands to the ``coroute`` parser."""

    def read_mission(args):
        from .io import read_action_plans, read_state

        instance = read_state(args.state)
        return instance, read_action_plans(instance, args.uav, args.ugv)

    def cmd_export(args) -> int:
        from .io.export import export

        instance, plan = read_mission(args)
        try:
            paths = export(instance, plan, args.format, args.out, origin=_origin(args), altitude_m=args.altitude,
                           per_sortie=args.per_sortie, nav2_frame=args.nav2_frame)
        except _field_errors() as exc:
            raise user_error(str(exc)) from None
        print("wrote " + ", ".join(str(p) for p in paths))
        return 0

    def cmd_detect(args) -> int:
        from .coverage import Camera
        from .detect import hazard_report, load_detector, plan_captures, run_survey
        from .io.atomic import atomic_write_text
        from .io.export import geo_mission
        from .io.export.geo import dump_json

        instance, plan = read_mission(args)
        try:
            camera = Camera.parse(args.camera)
            mission = geo_mission(instance, plan, _origin(args))
            if args.execution:
                captures = _executed_captures(args.execution, instance, mission.frame, camera.altitude_m, user_error)
            else:
                captures = plan_captures(mission, camera.altitude_m)
            options = {}
            if args.detector == "scene":
                if not args.scene:
                    raise user_error("--detector scene: give the scene with --scene F.geojson")
                options = {"scene": args.scene, "camera": camera}
            elif args.scene:
                raise user_error("--scene: only for --detector scene")
            else:
                for key in ("base_url", "model", "timeout_s", "retries"):
                    if getattr(args, key) is not None:
                        options[key] = getattr(args, key)
                if args.prompt_file:
                    options["prompt"] = Path(args.prompt_file).read_text(encoding="utf-8")
            detector = load_detector(args.detector, **options)
            files = _image_files(args.images, captures, user_error)
            captures = [replace(c, image=files[c.ins_id].name if c.ins_id in files else None) for c in captures]
            needs_image = args.detector != "scene"  # the simulated detector reads no pixels

            def image_of(capture):
                if capture.ins_id in files:
                    return files[capture.ins_id].read_bytes()
                return None if needs_image else b""

            results = run_survey(captures, detector, image_of)
        except _field_errors() as exc:
            raise user_error(str(exc)) from None
        report = hazard_report(results, camera, detector=args.detector, mission=instance.name)
        atomic_write_text(args.out, dump_json(report))
        meta = report["coroute"]
        print(f"wrote {args.out}: {meta['captures']} captures, {meta['flagged']} with hazards, "
              f"{meta['hazards']} detections, {meta['errors']} errors")
        return 0

    def cmd_map(args) -> int:
        from .io.export.render import save_geojson_figure

        try:
            save_geojson_figure([Path(f) for f in args.files], args.out, title=args.title)
        except ValueError as exc:
            raise user_error(str(exc)) from None
        print(f"wrote {args.out}")
        return 0

    p = sub.add_parser("export", help="export a plan to QGroundControl, Nav2, GeoJSON or KML")
    p.add_argument("state", metavar="STATE.yaml")
    p.add_argument("uav", metavar="UAV.yaml")
    p.add_argument("ugv", metavar="UGV.yaml")
    p.add_argument("--format", required=True, choices=("qgc", "nav2", "geojson", "kml"))
    p.add_argument("--out", required=True, metavar="FILE")
    p.add_argument("--origin", metavar="LAT,LON", help="WGS84 position of a planar instance's (0, 0) "
                                                       "(x east, y north); geodetic instances take none")
    p.add_argument("--altitude", type=argtypes.positive, default=7.0, metavar="M",
                   help="UAV flight altitude above take-off (qgc, kml; default 7, the paper's)")
    p.add_argument("--per-sortie", action="store_true", help="one file per sortie (qgc, nav2)")
    p.add_argument("--nav2-frame", default="gps", choices=("gps", "map"),
                   help="nav2: GPS waypoints (default) or map-frame x/y (needs no origin)")
    p.set_defaults(func=cmd_export)

    p = sub.add_parser("detect", help="run a hazard detector over a plan's captures; write a GeoJSON report")
    p.add_argument("state", metavar="STATE.yaml")
    p.add_argument("uav", metavar="UAV.yaml")
    p.add_argument("ugv", metavar="UGV.yaml")
    p.add_argument("--camera", required=True, metavar="hfov=DEG,vfov=DEG,altitude=M")
    p.add_argument("--out", required=True, metavar="REPORT.geojson")
    p.add_argument("--origin", metavar="LAT,LON", help="WGS84 position of a planar instance's (0, 0)")
    p.add_argument("--images", metavar="DIR", help="the images, named after the AOI: DIR/<aoi_id>.jpg|.png ...")
    p.add_argument("--execution", metavar="NAME.sim.json",
                   help="pose the captures where and when a simulated run's UAV arrived (coroute simulate's "
                        "files), not from the plan's schedule")
    p.add_argument("--detector", default="vision-chat", help="a registered detector (default vision-chat)")
    p.add_argument("--scene", metavar="F.geojson", help="scene detector: the simulated hazards (Points, label)")
    p.add_argument("--base-url", help="vision-chat: the endpoint (else COROUTE_VLM_BASE_URL, OPENAI_BASE_URL)")
    p.add_argument("--model", help="vision-chat: the model (else COROUTE_VLM_MODEL, gpt-4o)")
    p.add_argument("--prompt-file", metavar="F", help="vision-chat: a prompt replacing the default")
    p.add_argument("--timeout", dest="timeout_s", type=float, metavar="SEC", help="vision-chat: socket timeout")
    p.add_argument("--retries", type=int, metavar="N", help="vision-chat: retries on 429/5xx/timeouts")
    p.set_defaults(func=cmd_detect)

    def cmd_fly(args) -> int:
        import asyncio

        from .actions import plan_actions
        from .executors import MavsdkExecutor, Nav2Executor, run_alone
        from .io.export import export_frame
        from .mission.executor import ExecutionError

        instance, plan = read_mission(args)
        try:
            local = args.vehicle == "ugv" and args.nav2_mode == "map" and args.origin is None
            frame = instance.frame if local else export_frame(instance, _origin(args))
        except _field_errors() as exc:
            raise user_error(str(exc)) from None
        plans = plan_actions(instance, plan)
        if args.vehicle == "uav":
            executor = MavsdkExecutor(frame, system_address=args.connect, altitude_m=args.altitude,
                                      speed_mps=instance.uav.speed_mps, battery_j=instance.uav.battery_j)
        else:
            executor = Nav2Executor(frame, mode=args.nav2_mode)

        def report(action, t) -> None:
            energy = "" if t.energy_j is None else f", energy {t.energy_j:.0f} J"
            print(f"{t.time_s:8.1f} s  done {action.ins_id:3d} {action.kind:24s} {action.node or '-':6s} "
                  f"at ({t.x:.1f}, {t.y:.1f}) m{energy}", flush=True)

        try:
            asyncio.run(run_alone(executor, plans.uav if args.vehicle == "uav" else plans.ugv, report))
        except (ExecutionError, ImportError) as exc:
            raise user_error(str(exc)) from None
        return 0

    p = sub.add_parser("fly", help="run one vehicle's plan alone on PX4 (MAVSDK) or Nav2, e.g. in a simulator")
    p.add_argument("state", metavar="STATE.yaml")
    p.add_argument("uav", metavar="UAV.yaml")
    p.add_argument("ugv", metavar="UGV.yaml")
    p.add_argument("--vehicle", required=True, choices=("uav", "ugv"))
    p.add_argument("--origin", metavar="LAT,LON", help="WGS84 position of a planar instance's (0, 0)")
    p.add_argument("--connect", default="udpin://0.0.0.0:14540", metavar="URL",
                   help="uav: MAVSDK connection (default: PX4 SITL's udpin://0.0.0.0:14540)")
    p.add_argument("--altitude", type=argtypes.positive, default=7.0, metavar="M",
                   help="uav: cruise altitude (default 7)")
    p.add_argument("--nav2-mode", default="gps", choices=("gps", "map"),
                   help="ugv: FollowGPSWaypoints (default) or map-frame NavigateToPose")
    p.set_defaults(func=cmd_fly)

    p = sub.add_parser("map", help="draw GeoJSON files (exports, hazard reports, cells) to a PNG")
    p.add_argument("files", nargs="+", metavar="FILE.geojson")
    p.add_argument("--out", required=True, metavar="FILE.png")
    p.add_argument("--title")
    p.set_defaults(func=cmd_map)


def _executed_captures(path: str, instance, frame, altitude_m: float, user_error):
    """The captures of ``coroute detect --execution``: a simulated run of this mission, read back."""
    import json

    from .detect import executed_captures
    from .sim.output import read_result

    try:
        mission = json.loads(Path(path).read_text(encoding="utf-8")).get("mission")
        if mission != instance.name:
            raise user_error(f"--execution: {path} is a run of mission {mission!r}, not of {instance.name!r}")
        result = read_result(path, instance)
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise user_error(f"--execution: cannot read {path} ({exc})") from None
    return executed_captures(result, frame, altitude_m)


def _image_files(folder: str | None, captures, user_error) -> dict[int, Path]:
    """``ins_id`` -> the image of that capture: ``folder/<aoi_id>`` with one of :data:`IMAGE_SUFFIXES`."""
    if folder is None:
        return {}
    folder = Path(folder)
    if not folder.is_dir():
        raise user_error(f"--images: no such folder: {folder}")
    found = {}
    for c in captures:
        for suffix in IMAGE_SUFFIXES:
            path = folder / f"{c.aoi_id}{suffix}"
            if path.is_file():
                found[c.ins_id] = path
                break
    return found
