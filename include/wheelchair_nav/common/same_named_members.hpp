#pragma once
// Members that bear the same name in two places (a parameter and a config member; a core
// struct and its message), listed once: a key cannot drift from the member it sets (a reader's
// classic slip: one member read from another's key). Members whose names differ (a unit
// suffix, a checked read) are written one by one.
#include <string>

#include <boost/preprocessor/seq/elem.hpp>
#include <boost/preprocessor/seq/for_each.hpp>
#include <boost/preprocessor/stringize.hpp>
#include <boost/preprocessor/variadic/to_seq.hpp>

/// For each listed member m of `config`: config.m = params.get("m", config.m) (the member's
/// value the default), with `params` a ParamReader or YamlParamReader:
///   WHEELCHAIR_NAV_READ_SAME_NAMED(p, intrinsics, width, height, fx, fy, cx, cy);
#define WHEELCHAIR_NAV_READ_SAME_NAMED(params, config, ...)                                    \
  BOOST_PP_SEQ_FOR_EACH(WHEELCHAIR_NAV_READ_SAME_NAMED_ONE, (params)(config)(""), \
                        BOOST_PP_VARIADIC_TO_SEQ(__VA_ARGS__))

/// The same with every key prefixed ("encoder_noise_" for the EKF's encoder model):
///   WHEELCHAIR_NAV_READ_PREFIXED(p, "encoder_noise_", noise, floor_sigma) reads encoder_noise_floor_sigma.
#define WHEELCHAIR_NAV_READ_PREFIXED(params, prefix, config, ...)                                 \
  BOOST_PP_SEQ_FOR_EACH(WHEELCHAIR_NAV_READ_SAME_NAMED_ONE, (params)(config)(prefix), \
                        BOOST_PP_VARIADIC_TO_SEQ(__VA_ARGS__))

// (params)(config)(prefix), member -> one statement.
#define WHEELCHAIR_NAV_READ_SAME_NAMED_ONE(r, context, member)                                        \
  (BOOST_PP_SEQ_ELEM(1, context)).member = (BOOST_PP_SEQ_ELEM(0, context))                          \
                                               .get(std::string(BOOST_PP_SEQ_ELEM(2, context)) +     \
                                                        BOOST_PP_STRINGIZE(member),                   \
                                                    (BOOST_PP_SEQ_ELEM(1, context)).member);

/// For each listed member m: to.m = from.m (a core struct into its message, a dynamic_reconfigure
/// config into the core's):
///   WHEELCHAIR_NAV_COPY_SAME_NAMED(errors, msg, final_pos_err_m, heading_err_deg);
#define WHEELCHAIR_NAV_COPY_SAME_NAMED(from, to, ...)                                           \
  BOOST_PP_SEQ_FOR_EACH(WHEELCHAIR_NAV_COPY_SAME_NAMED_ONE, (from)(to), BOOST_PP_VARIADIC_TO_SEQ(__VA_ARGS__))

#define WHEELCHAIR_NAV_COPY_SAME_NAMED_ONE(r, context, member) \
  (BOOST_PP_SEQ_ELEM(1, context)).member = (BOOST_PP_SEQ_ELEM(0, context)).member;
