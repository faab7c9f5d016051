"""ament_python package airship_dt_control: ships airship_dt_control and airship_sim."""

from glob import glob

from setuptools import find_packages, setup

PACKAGE = "airship_dt_control"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(include=["airship_dt_control", "airship_dt_control.*",
                                    "airship_sim", "airship_sim.*"]),
    package_data={"airship_dt_control": ["py.typed"], "airship_sim": ["py.typed"]},
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        (f"share/{PACKAGE}/launch", glob("launch/*.py")),
        (f"share/{PACKAGE}/msg_configs", glob("msg_configs/*.yaml")),
        (f"share/{PACKAGE}/msg_configs/scenarios", glob("msg_configs/scenarios/*.yaml")),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="airship_dt_control maintainers",
    maintainer_email="maintainers@airship-dt.invalid",
    description="DT (automatic Taylor series) simulation and landing control of an airship",
    license="Apache-2.0",
    python_requires=">=3.10",
    entry_points={
        "console_scripts": [
            "dt_demo = airship_dt_control.demo:main",
            "recorder = airship_sim.ros.recorder_node:main",
            "player = airship_sim.ros.player_node:main",
            "bag_info = airship_sim.bag.info:main",
            "bag_plot = airship_sim.bag.plot:main",
            "bag_recover = airship_sim.bag.recover:main",
            "airship_simulator = airship_sim.ros.simulator_node:main",
            "airship_controller = airship_dt_control.ros.controller_node:main",
            "run_landing = airship_dt_control.ros.run_landing:main",
            "replay_check = airship_dt_control.ros.replay_check:main",
            "landing_campaign = airship_dt_control.campaign:main",
            "paper_figure = airship_dt_control.paper_figure:main",
        ],
    },
)
