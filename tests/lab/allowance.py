"""How much of a check's pass allowance a graded result uses: 0 = exact, 1 = on the threshold,
above 1 = fails. The worst metric of the result's views (check_lab.py's worst()) against the
check's `require`: an error metric over its bound (max |error| or the share of texels over the
tolerance), an image's dissimilarity 1 - SSIM over 1 - ssim_min and its mean squared error over
the one PSNR allows, 10^((psnr_min - PSNR) / 10), whichever is larger. None for a stress check
(graded by the share of its inputs that hold) or a result without metrics."""


def allowance_used(check: dict, worst: dict):
    req = check.get("require", {})
    if check.get("compare") == "stress" or not worst:
        return None
    if check.get("compare") == "values":
        if "over_tolerance_max" in req:
            return worst.get("over_tolerance", 0.0) / req["over_tolerance_max"]
        if "max_abs_max" in req:
            return worst["max_abs"] / req["max_abs_max"]
        return None
    used = [(1.0 - worst["ssim"]) / (1.0 - req["ssim_min"])] if "ssim_min" in req and "ssim" in worst else []
    if "psnr_min" in req and "psnr" in worst:
        psnr = worst["psnr"]
        used.append(0.0 if psnr == float("inf") else 10.0 ** ((req["psnr_min"] - psnr) / 10.0))
    return max(used) if used else None
