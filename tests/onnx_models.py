"""Tiny hand-built ONNX models for the submission tests (valid, NaN-emitting, wrong shape)."""

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper


def _zero_of_raster(out_shape):
    """Input, output, initialisers and nodes computing z = 0·mean(obs) for a raster batch."""
    inp = helper.make_tensor_value_info("obs", TensorProto.UINT8, ["N", 100, 100, 5])
    out = helper.make_tensor_value_info("a_plus", TensorProto.FLOAT, out_shape)
    axes = numpy_helper.from_array(np.array([1, 2, 3], np.int64), "axes")
    zero = numpy_helper.from_array(np.array(0.0, np.float32), "zero")
    nodes = [
        helper.make_node("Cast", ["obs"], ["x"], to=TensorProto.FLOAT),
        helper.make_node("ReduceMean", ["x", "axes"], ["m"], keepdims=0),
        helper.make_node("Mul", ["m", "zero"], ["z"]),
    ]
    return inp, out, [axes, zero], nodes


def raster_model(path, kind="zero", opset=18):
    """uint8 (N, 100, 100, 5) → float (N,): "zero" (0), "nan" (0/0), "floor" (+3, the top of
    the action bounds), "wide" (N, 2)."""
    inp, out, inits, nodes = _zero_of_raster(None)
    if kind == "zero":
        nodes.append(helper.make_node("Identity", ["z"], ["a_plus"]))
    elif kind == "nan":
        nodes.append(helper.make_node("Div", ["z", "z"], ["a_plus"]))
    elif kind == "floor":
        inits.append(numpy_helper.from_array(np.array(3.0, np.float32), "three"))
        nodes.append(helper.make_node("Add", ["z", "three"], ["a_plus"]))
    elif kind == "wide":
        nodes += [
            helper.make_node("Unsqueeze", ["z", "one"], ["zu"]),
            helper.make_node("Concat", ["zu", "zu"], ["a_plus"], axis=1),
        ]
    if kind == "wide":
        inits.append(numpy_helper.from_array(np.array([1], np.int64), "one"))
    graph = helper.make_graph(nodes, "raster_policy", [inp], [out], inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", opset)])
    model.ir_version = 8
    onnx.save(model, str(path))
    return path


def hostile_model(path, kind="loop", opset=18):
    """Valid, self-contained, tiny models that attack the scorer: "loop" (a Loop of 10¹²
    iterations around an Add) or "alloc" (Expand to N·2³³ floats, 32 GiB per agent, shaped by
    the input so nothing can be folded at load time)."""
    inp, out, inits, nodes = _zero_of_raster(["N"])
    if kind == "loop":
        body = helper.make_graph(
            [
                helper.make_node("Identity", ["c_in"], ["c_out"]),
                helper.make_node("Add", ["v_in", "step"], ["v_out"]),
            ],
            "body",
            [
                helper.make_tensor_value_info("i", TensorProto.INT64, []),
                helper.make_tensor_value_info("c_in", TensorProto.BOOL, []),
                helper.make_tensor_value_info("v_in", TensorProto.FLOAT, []),
            ],
            [
                helper.make_tensor_value_info("c_out", TensorProto.BOOL, []),
                helper.make_tensor_value_info("v_out", TensorProto.FLOAT, []),
            ],
            [numpy_helper.from_array(np.array(1.0, np.float32), "step")],
        )
        inits += [
            numpy_helper.from_array(np.array(10**12, np.int64), "trips"),
            numpy_helper.from_array(np.array(True), "cond"),
            numpy_helper.from_array(np.array(0.0, np.float32), "v0"),
        ]
        nodes += [
            helper.make_node("ReduceSum", ["m"], ["s"], keepdims=0),
            helper.make_node("Add", ["s", "v0"], ["start"]),
            helper.make_node("Loop", ["trips", "cond", "start"], ["v"], body=body),
        ]
    else:
        inits += [
            numpy_helper.from_array(np.array([2**33], np.int64), "big"),
            numpy_helper.from_array(np.array(1.0, np.float32), "one"),
            numpy_helper.from_array(np.array([0], np.int64), "first"),
        ]
        nodes += [
            helper.make_node("Shape", ["obs"], ["shp"]),
            helper.make_node("Gather", ["shp", "first"], ["n"]),
            helper.make_node("Mul", ["n", "big"], ["size"]),
            helper.make_node("Expand", ["one", "size"], ["huge"]),
            helper.make_node("ReduceSum", ["huge"], ["v"], keepdims=0),
        ]
    nodes += [
        helper.make_node("Mul", ["v", "zero"], ["v0z"]),
        helper.make_node("Add", ["z", "v0z"], ["a_plus"]),
    ]
    graph = helper.make_graph(nodes, "hostile_policy", [inp], [out], inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", opset)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path
