from setuptools import find_packages, setup

package_name = "granchain_ros"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(include=[package_name, f"{package_name}.*"]),
    package_data={package_name: ["scenes/*.yaml"]},
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{package_name}"]),
        (f"share/{package_name}", ["package.xml"]),
        (f"share/{package_name}/launch", ["launch/rig.launch.yaml", "launch/two_rigs.launch.yaml"]),
    ],
    install_requires=["numpy", "scipy", "numba", "PyYAML", "mcap", "pyuff", "pyvisa", "pyvisa-py", "rerun-sdk", "distributed", "pyarrow"],
    python_requires=">=3.11",
    zip_safe=True,
    maintainer="granchain developers",
    maintainer_email="granchain@example.org",
    description="Digital twin of an ultrasonic granular-chain rig (ROS 2 node suite).",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "granchain = granchain_ros.cli:main",
            "granchain-function-generator = granchain_ros.nodes.function_generator:main",
            "granchain-horn = granchain_ros.nodes.horn:main",
            "granchain-chain = granchain_ros.nodes.chain:main",
            "granchain-vibrometer = granchain_ros.nodes.vibrometer:main",
            "granchain-spectrum = granchain_ros.nodes.spectrum:main",
            "granchain-recorder = granchain_ros.nodes.recorder:main",
            "granchain-file-source = granchain_ros.nodes.sources:main_file_source",
            "granchain-replay = granchain_ros.nodes.sources:main_replay",
            "granchain-visualiser = granchain_ros.nodes.visualiser:main",
            "granchain-twin = granchain_ros.nodes.twin:main",
        ],
    },
)
